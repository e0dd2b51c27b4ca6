task: gridworld
id: t3_15
tier: 3
seed: 5300019
reference: {answer: '["C3,2", "C2,2", "C2,3", "C1,3", "C1,4", "C1,5", "C2,5", "C3,5", "C4,5"]', cost: 8.0,
  lower_bound: 8.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)',
  proven: true, solver: bfs+held-karp, seconds: 0.00024569700002530226}
rows: 5
cols: 5
obstacles: ['C1,2', 'C3,3', 'C4,2', 'C4,4', 'C5,4']
goals: ['C1,4', 'C2,5', 'C3,5', 'C4,5']
start: C3,2
