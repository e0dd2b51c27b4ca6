task: gridworld
id: t1_04
tier: 1
seed: 5100007
reference: {answer: '["C3,2", "C3,3", "C3,2", "C3,1", "C2,1", "C2,2", "C2,3", "C1,3"]', cost: 7.0, lower_bound: 7.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00022039800001039112}
rows: 4
cols: 4
obstacles: ['C1,1', 'C1,2', 'C1,4', 'C4,1', 'C4,4']
goals: ['C1,3', 'C2,2', 'C3,1', 'C3,3']
start: C3,2
