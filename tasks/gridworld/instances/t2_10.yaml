task: gridworld
id: t2_10
tier: 2
seed: 5200014
reference: {answer: '["C2,3", "C2,2", "C3,2", "C3,3", "C3,4", "C2,4", "C1,4", "C1,5"]', cost: 7.0, lower_bound: 7.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00021271600002137347}
rows: 4
cols: 5
obstacles: ['C1,3', 'C3,1', 'C4,3', 'C4,4', 'C4,5']
goals: ['C1,5', 'C2,4', 'C3,2', 'C3,4']
start: C2,3
