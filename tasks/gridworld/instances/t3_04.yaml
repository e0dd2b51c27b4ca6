task: gridworld
id: t3_04
tier: 3
seed: 5300006
reference: {answer: '["C1,2", "C2,2", "C1,2", "C1,3", "C2,3", "C3,3", "C4,3", "C4,4", "C5,4"]', cost: 8.0,
  lower_bound: 8.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)',
  proven: true, solver: bfs+held-karp, seconds: 0.0002618999999981497}
rows: 5
cols: 5
obstacles: ['C2,5', 'C3,4', 'C4,5', 'C5,2', 'C5,3']
goals: ['C1,3', 'C2,2', 'C3,3', 'C5,4']
start: C1,2
