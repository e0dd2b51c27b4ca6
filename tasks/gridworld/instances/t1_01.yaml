task: gridworld
id: t1_01
tier: 1
seed: 5100002
reference: {answer: '["C2,3", "C1,3", "C2,3", "C3,3", "C3,2", "C4,2", "C4,1"]', cost: 6.0, lower_bound: 6.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00029609000000618835}
rows: 4
cols: 4
obstacles: ['C1,2', 'C2,2', 'C3,1', 'C3,4', 'C4,3']
goals: ['C1,3', 'C3,3', 'C4,1', 'C4,2']
start: C2,3
