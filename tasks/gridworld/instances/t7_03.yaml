task: gridworld
id: t7_03
tier: 7
seed: 5700005
reference: {answer: '["C3,2", "C3,3", "C3,2", "C3,1", "C2,1", "C3,1", "C4,1", "C4,2", "C5,2", "C5,3",
    "C6,3", "C6,4", "C6,5", "C5,5", "C5,6", "C6,6", "C6,7"]', cost: 16.0, lower_bound: 16.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0010220649999723719}
rows: 6
cols: 7
obstacles: ['C1,5', 'C1,7', 'C2,2', 'C2,4', 'C3,4', 'C3,6', 'C4,3', 'C4,6', 'C5,4', 'C5,7']
goals: ['C2,1', 'C3,1', 'C3,3', 'C4,2', 'C5,3', 'C5,5', 'C6,7']
start: C3,2
