task: gridworld
id: t3_11
tier: 3
seed: 5300014
reference: {answer: '["C2,1", "C2,2", "C2,3", "C1,3", "C2,3", "C3,3", "C4,3", "C4,4"]', cost: 7.0, lower_bound: 7.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00034413699995639035}
rows: 5
cols: 5
obstacles: ['C1,1', 'C1,2', 'C1,4', 'C1,5', 'C5,5']
goals: ['C1,3', 'C2,3', 'C4,3', 'C4,4']
start: C2,1
