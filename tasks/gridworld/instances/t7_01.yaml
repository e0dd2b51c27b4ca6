task: gridworld
id: t7_01
tier: 7
seed: 5700003
reference: {answer: '["C1,2", "C2,2", "C3,2", "C3,3", "C4,3", "C5,3", "C5,2", "C6,2", "C5,2", "C5,3",
    "C4,3", "C4,4", "C3,4", "C3,5", "C3,6", "C4,6", "C4,7"]', cost: 16.0, lower_bound: 16.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0010835369999995237}
rows: 6
cols: 7
obstacles: ['C1,1', 'C1,6', 'C3,1', 'C4,2', 'C4,5', 'C5,4', 'C5,5', 'C6,3', 'C6,4', 'C6,5']
goals: ['C2,2', 'C3,2', 'C3,6', 'C4,4', 'C4,6', 'C4,7', 'C6,2']
start: C1,2
