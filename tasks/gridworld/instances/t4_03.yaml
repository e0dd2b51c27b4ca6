task: gridworld
id: t4_03
tier: 4
seed: 5400012
reference: {answer: '["C2,4", "C1,4", "C1,3", "C2,3", "C3,3", "C4,3", "C4,2", "C5,2", "C5,1", "C4,1"]',
  cost: 9.0, lower_bound: 9.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.000555769000015971}
rows: 5
cols: 5
obstacles: ['C1,2', 'C2,2', 'C2,5', 'C3,5', 'C4,4', 'C4,5', 'C5,4', 'C5,5']
goals: ['C1,3', 'C1,4', 'C3,3', 'C4,1', 'C4,3', 'C5,2']
start: C2,4
