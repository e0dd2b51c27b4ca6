task: gridworld
id: t1_12
tier: 1
seed: 5100017
reference: {answer: '["C3,4", "C2,4", "C3,4", "C4,4", "C4,3", "C4,2", "C4,1"]', cost: 6.0, lower_bound: 6.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00024088999998639338}
rows: 4
cols: 4
obstacles: ['C1,2', 'C1,4', 'C2,2', 'C3,1', 'C3,2']
goals: ['C2,4', 'C4,1', 'C4,2', 'C4,4']
start: C3,4
