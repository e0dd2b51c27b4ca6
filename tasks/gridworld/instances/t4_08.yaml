task: gridworld
id: t4_08
tier: 4
seed: 5400022
reference: {answer: '["C5,4", "C5,3", "C4,3", "C4,2", "C4,1", "C3,1", "C4,1", "C4,2", "C4,3", "C3,3",
    "C3,4", "C3,5", "C3,4", "C2,4"]', cost: 13.0, lower_bound: 13.0, bound_method: 'exact: BFS distances
    + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0005376710000177809}
rows: 5
cols: 5
obstacles: ['C1,2', 'C1,3', 'C1,5', 'C2,2', 'C2,3', 'C3,2', 'C5,2', 'C5,5']
goals: ['C2,4', 'C3,1', 'C3,5', 'C4,1', 'C4,2', 'C5,3']
start: C5,4
