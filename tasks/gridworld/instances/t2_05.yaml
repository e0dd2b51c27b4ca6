task: gridworld
id: t2_05
tier: 2
seed: 5200007
reference: {answer: '["C3,4", "C3,3", "C3,2", "C3,1", "C2,1", "C1,1", "C1,2"]', cost: 6.0, lower_bound: 6.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00027910899996186345}
rows: 4
cols: 5
obstacles: ['C1,3', 'C1,4', 'C2,5', 'C3,5', 'C4,3']
goals: ['C1,1', 'C1,2', 'C2,1', 'C3,1']
start: C3,4
