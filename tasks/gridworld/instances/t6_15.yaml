task: gridworld
id: t6_15
tier: 6
seed: 5600026
reference: {answer: '["C6,5", "C5,5", "C4,5", "C3,5", "C3,6", "C3,5", "C2,5", "C3,5", "C3,4", "C4,4",
    "C5,4", "C5,3", "C5,2", "C6,2"]', cost: 13.0, lower_bound: 13.0, bound_method: 'exact: BFS distances
    + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0010857660000169744}
rows: 6
cols: 6
obstacles: ['C1,1', 'C1,3', 'C1,6', 'C2,1', 'C2,2', 'C2,3', 'C2,4', 'C2,6', 'C4,3', 'C6,4']
goals: ['C2,5', 'C3,4', 'C3,5', 'C3,6', 'C4,5', 'C5,4', 'C6,2']
start: C6,5
