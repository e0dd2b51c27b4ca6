task: gridworld
id: t1_17
tier: 1
seed: 5100023
reference: {answer: '["C2,3", "C3,3", "C2,3", "C2,2", "C2,1", "C3,1", "C2,1", "C1,1"]', cost: 7.0, lower_bound: 7.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00020697100001143554}
rows: 4
cols: 4
obstacles: ['C2,4', 'C3,2', 'C3,4', 'C4,2', 'C4,3']
goals: ['C1,1', 'C2,2', 'C3,1', 'C3,3']
start: C2,3
