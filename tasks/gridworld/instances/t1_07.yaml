task: gridworld
id: t1_07
tier: 1
seed: 5100011
reference: {answer: '["C4,4", "C3,4", "C2,4", "C2,3", "C1,3", "C1,4", "C1,3", "C1,2"]', cost: 7.0, lower_bound: 7.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00021717199996373893}
rows: 4
cols: 4
obstacles: ['C1,1', 'C2,1', 'C3,3', 'C4,1', 'C4,3']
goals: ['C1,2', 'C1,4', 'C2,3', 'C2,4']
start: C4,4
