task: gridworld
id: t4_13
tier: 4
seed: 5400030
reference: {answer: '["C5,4", "C4,4", "C4,3", "C4,2", "C4,1", "C3,1", "C3,2", "C2,2", "C1,2"]', cost: 8.0,
  lower_bound: 8.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)',
  proven: true, solver: bfs+held-karp, seconds: 0.0004546139999774823}
rows: 5
cols: 5
obstacles: ['C1,4', 'C1,5', 'C2,3', 'C3,3', 'C3,4', 'C3,5', 'C5,1', 'C5,2']
goals: ['C1,2', 'C3,1', 'C3,2', 'C4,1', 'C4,2', 'C4,4']
start: C5,4
