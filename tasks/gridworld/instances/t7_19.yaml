task: gridworld
id: t7_19
tier: 7
seed: 5700022
reference: {answer: '["C6,1", "C5,1", "C4,1", "C3,1", "C2,1", "C2,2", "C2,3", "C2,4", "C3,4", "C3,5",
    "C3,6", "C3,7", "C3,6", "C3,5", "C3,4", "C4,4", "C5,4", "C6,4", "C6,5", "C6,6", "C5,6"]', cost: 20.0,
  lower_bound: 20.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)',
  proven: true, solver: bfs+held-karp, seconds: 0.0013337839999962853}
rows: 6
cols: 7
obstacles: ['C2,7', 'C3,2', 'C3,3', 'C4,6', 'C5,2', 'C5,3', 'C5,5', 'C5,7', 'C6,3', 'C6,7']
goals: ['C2,3', 'C3,4', 'C3,7', 'C4,1', 'C5,6', 'C6,4', 'C6,6']
start: C6,1
