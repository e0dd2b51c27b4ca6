task: gridworld
id: t4_16
tier: 4
seed: 5400038
reference: {answer: '["C3,3", "C4,3", "C4,2", "C5,2", "C5,1", "C5,2", "C4,2", "C3,2", "C3,3", "C2,3",
    "C3,3", "C3,4", "C3,5", "C4,5"]', cost: 13.0, lower_bound: 13.0, bound_method: 'exact: BFS distances
    + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0004704349999542501}
rows: 5
cols: 5
obstacles: ['C1,1', 'C1,3', 'C1,4', 'C1,5', 'C2,2', 'C2,5', 'C4,1', 'C4,4']
goals: ['C2,3', 'C3,2', 'C4,2', 'C4,3', 'C4,5', 'C5,1']
start: C3,3
