task: gridworld
id: t3_16
tier: 3
seed: 5300020
reference: {answer: '["C1,1", "C2,1", "C2,2", "C3,2", "C3,3", "C3,4", "C4,4", "C4,5"]', cost: 7.0, lower_bound: 7.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00040532000002713175}
rows: 5
cols: 5
obstacles: ['C2,5', 'C4,2', 'C4,3', 'C5,3', 'C5,4']
goals: ['C2,1', 'C3,2', 'C4,4', 'C4,5']
start: C1,1
