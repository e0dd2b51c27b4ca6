task: gridworld
id: t2_13
tier: 2
seed: 5200018
reference: {answer: '["C3,1", "C2,1", "C1,1", "C2,1", "C3,1", "C4,1", "C4,2", "C4,3", "C4,4", "C3,4",
    "C2,4", "C2,5", "C2,4", "C1,4"]', cost: 13.0, lower_bound: 13.0, bound_method: 'exact: BFS distances
    + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00036611199999470045}
rows: 4
cols: 5
obstacles: ['C1,2', 'C1,3', 'C1,5', 'C2,2', 'C3,3']
goals: ['C1,1', 'C1,4', 'C2,5', 'C4,4']
start: C3,1
