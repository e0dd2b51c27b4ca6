task: gridworld
id: t1_18
tier: 1
seed: 5100024
reference: {answer: '["C2,1", "C1,1", "C2,1", "C3,1", "C4,1", "C4,2", "C4,3"]', cost: 6.0, lower_bound: 6.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00020736099997975543}
rows: 4
cols: 4
obstacles: ['C1,2', 'C2,2', 'C2,3', 'C2,4', 'C3,2']
goals: ['C1,1', 'C3,1', 'C4,1', 'C4,3']
start: C2,1
