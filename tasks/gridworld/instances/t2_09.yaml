task: gridworld
id: t2_09
tier: 2
seed: 5200012
reference: {answer: '["C3,1", "C2,1", "C2,2", "C2,3", "C3,3", "C4,3", "C4,2"]', cost: 6.0, lower_bound: 6.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00020899300000110088}
rows: 4
cols: 5
obstacles: ['C1,2', 'C2,5', 'C3,5', 'C4,4', 'C4,5']
goals: ['C2,1', 'C2,3', 'C4,2', 'C4,3']
start: C3,1
