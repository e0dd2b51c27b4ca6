task: gridworld
id: t7_06
tier: 7
seed: 5700008
reference: {answer: '["C2,2", "C1,2", "C2,2", "C2,3", "C3,3", "C3,4", "C3,5", "C2,5", "C2,6", "C1,6",
    "C2,6", "C2,7", "C3,7", "C4,7", "C5,7", "C6,7"]', cost: 15.0, lower_bound: 15.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0012312000000065382}
rows: 6
cols: 7
obstacles: ['C1,1', 'C1,4', 'C1,7', 'C3,1', 'C3,2', 'C4,2', 'C4,5', 'C5,5', 'C6,1', 'C6,5']
goals: ['C1,2', 'C1,6', 'C2,6', 'C2,7', 'C3,5', 'C3,7', 'C6,7']
start: C2,2
