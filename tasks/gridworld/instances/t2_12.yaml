task: gridworld
id: t2_12
tier: 2
seed: 5200016
reference: {answer: '["C2,5", "C2,4", "C1,4", "C2,4", "C2,3", "C3,3", "C3,2", "C3,1", "C2,1"]', cost: 8.0,
  lower_bound: 8.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)',
  proven: true, solver: bfs+held-karp, seconds: 0.00023645499999247477}
rows: 4
cols: 5
obstacles: ['C1,3', 'C2,2', 'C3,5', 'C4,3', 'C4,5']
goals: ['C1,4', 'C2,1', 'C2,3', 'C3,1']
start: C2,5
