task: gridworld
id: t3_07
tier: 3
seed: 5300010
reference: {answer: '["C1,4", "C1,5", "C2,5", "C3,5", "C4,5", "C4,4", "C5,4", "C4,4", "C3,4", "C3,3",
    "C3,2", "C4,2", "C4,1", "C5,1"]', cost: 13.0, lower_bound: 13.0, bound_method: 'exact: BFS distances
    + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00026437399998258115}
rows: 5
cols: 5
obstacles: ['C2,2', 'C2,4', 'C3,1', 'C4,3', 'C5,2']
goals: ['C3,3', 'C4,5', 'C5,1', 'C5,4']
start: C1,4
