task: gridworld
id: t2_19
tier: 2
seed: 5200024
reference: {answer: '["C1,2", "C1,3", "C2,3", "C2,2", "C3,2", "C3,1", "C4,1"]', cost: 6.0, lower_bound: 6.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00033464099999491737}
rows: 4
cols: 5
obstacles: ['C2,5', 'C3,3', 'C3,4', 'C4,3', 'C4,5']
goals: ['C2,2', 'C2,3', 'C3,2', 'C4,1']
start: C1,2
