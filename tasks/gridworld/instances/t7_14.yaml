task: gridworld
id: t7_14
tier: 7
seed: 5700017
reference: {answer: '["C2,4", "C2,5", "C1,5", "C1,6", "C1,5", "C1,4", "C2,4", "C3,4", "C4,4", "C5,4",
    "C5,3", "C5,2", "C4,2", "C3,2", "C3,3", "C3,2", "C2,2", "C2,1", "C1,1"]', cost: 18.0, lower_bound: 18.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0009700680000150896}
rows: 6
cols: 7
obstacles: ['C1,3', 'C2,3', 'C2,7', 'C3,1', 'C3,6', 'C4,5', 'C5,5', 'C5,6', 'C6,1', 'C6,5']
goals: ['C1,1', 'C1,6', 'C2,5', 'C3,3', 'C5,2', 'C5,3', 'C5,4']
start: C2,4
