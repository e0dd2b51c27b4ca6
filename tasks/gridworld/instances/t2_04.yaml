task: gridworld
id: t2_04
tier: 2
seed: 5200006
reference: {answer: '["C3,1", "C3,2", "C4,2", "C4,3", "C4,4", "C4,3", "C3,3", "C2,3", "C1,3", "C1,2"]',
  cost: 9.0, lower_bound: 9.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.00033984200001668796}
rows: 4
cols: 5
obstacles: ['C1,4', 'C1,5', 'C2,1', 'C2,2', 'C2,5']
goals: ['C1,2', 'C4,2', 'C4,3', 'C4,4']
start: C3,1
