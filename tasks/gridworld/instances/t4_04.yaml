task: gridworld
id: t4_04
tier: 4
seed: 5400016
reference: {answer: '["C5,3", "C5,4", "C4,4", "C3,4", "C3,3", "C3,2", "C3,3", "C2,3", "C2,4", "C1,4"]',
  cost: 9.0, lower_bound: 9.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.0004427669999813588}
rows: 5
cols: 5
obstacles: ['C1,1', 'C1,2', 'C1,3', 'C2,2', 'C3,5', 'C4,5', 'C5,1', 'C5,2']
goals: ['C1,4', 'C2,3', 'C2,4', 'C3,2', 'C3,3', 'C5,4']
start: C5,3
