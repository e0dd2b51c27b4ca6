task: gridworld
id: t2_02
tier: 2
seed: 5200003
reference: {answer: '["C4,5", "C4,4", "C4,3", "C3,3", "C2,3", "C2,2", "C1,2", "C1,3", "C1,4"]', cost: 8.0,
  lower_bound: 8.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)',
  proven: true, solver: bfs+held-karp, seconds: 0.00040830200003938444}
rows: 4
cols: 5
obstacles: ['C1,1', 'C2,1', 'C2,5', 'C3,1', 'C3,4']
goals: ['C1,3', 'C1,4', 'C2,2', 'C2,3']
start: C4,5
