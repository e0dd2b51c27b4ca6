task: gridworld
id: t7_08
tier: 7
seed: 5700010
reference: {answer: '["C5,3", "C5,2", "C6,2", "C6,1", "C6,2", "C6,3", "C6,4", "C6,5", "C5,5", "C4,5",
    "C4,4", "C4,3", "C4,2", "C3,2", "C2,2", "C2,3", "C2,2", "C1,2"]', cost: 17.0, lower_bound: 17.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0009769499999947584}
rows: 6
cols: 7
obstacles: ['C1,1', 'C1,4', 'C1,7', 'C2,5', 'C3,3', 'C3,7', 'C5,4', 'C5,6', 'C5,7', 'C6,6']
goals: ['C1,2', 'C2,3', 'C4,3', 'C4,4', 'C6,1', 'C6,2', 'C6,5']
start: C5,3
