task: gridworld
id: t6_01
tier: 6
seed: 5600004
reference: {answer: '["C5,4", "C6,4", "C6,5", "C6,6", "C5,6", "C4,6", "C4,5", "C5,5", "C5,4", "C5,3",
    "C4,3", "C3,3", "C2,3", "C2,2"]', cost: 13.0, lower_bound: 13.0, bound_method: 'exact: BFS distances
    + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0011258779999820945}
rows: 6
cols: 6
obstacles: ['C1,2', 'C1,3', 'C1,5', 'C2,1', 'C2,4', 'C2,5', 'C3,4', 'C3,5', 'C3,6', 'C6,1']
goals: ['C2,2', 'C2,3', 'C4,6', 'C5,3', 'C5,5', 'C6,4', 'C6,6']
start: C5,4
