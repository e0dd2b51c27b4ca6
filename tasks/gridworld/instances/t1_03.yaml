task: gridworld
id: t1_03
tier: 1
seed: 5100006
reference: {answer: '["C2,1", "C1,1", "C1,2", "C1,1", "C2,1", "C3,1", "C3,2", "C3,3", "C3,4", "C4,4"]',
  cost: 9.0, lower_bound: 9.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.00020932699999320903}
rows: 4
cols: 4
obstacles: ['C2,2', 'C2,3', 'C2,4', 'C4,1', 'C4,3']
goals: ['C1,2', 'C3,3', 'C3,4', 'C4,4']
start: C2,1
