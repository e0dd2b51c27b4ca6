task: gridworld
id: t3_18
tier: 3
seed: 5300022
reference: {answer: '["C1,4", "C2,4", "C2,5", "C3,5", "C3,4", "C3,3", "C3,2", "C3,1", "C4,1"]', cost: 8.0,
  lower_bound: 8.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)',
  proven: true, solver: bfs+held-karp, seconds: 0.0002480659999832824}
rows: 5
cols: 5
obstacles: ['C1,3', 'C1,5', 'C2,1', 'C4,5', 'C5,1']
goals: ['C3,2', 'C3,3', 'C3,5', 'C4,1']
start: C1,4
