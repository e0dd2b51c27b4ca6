task: gridworld
id: t2_11
tier: 2
seed: 5200015
reference: {answer: '["C1,3", "C1,4", "C2,4", "C2,5", "C2,4", "C2,3", "C2,2", "C2,1", "C3,1"]', cost: 8.0,
  lower_bound: 8.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)',
  proven: true, solver: bfs+held-karp, seconds: 0.0010168640000074447}
rows: 4
cols: 5
obstacles: ['C1,2', 'C1,5', 'C3,4', 'C4,2', 'C4,5']
goals: ['C1,4', 'C2,2', 'C2,5', 'C3,1']
start: C1,3
