task: gridworld
id: t3_03
tier: 3
seed: 5300004
reference: {answer: '["C4,2", "C5,2", "C5,3", "C5,4", "C5,3", "C5,2", "C4,2", "C3,2", "C3,3", "C3,4",
    "C3,3", "C2,3", "C1,3"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00024639400004389245}
rows: 5
cols: 5
obstacles: ['C1,4', 'C2,4', 'C4,3', 'C4,4', 'C4,5']
goals: ['C1,3', 'C3,4', 'C5,2', 'C5,4']
start: C4,2
