task: gridworld
id: t3_10
tier: 3
seed: 5300013
reference: {answer: '["C1,2", "C1,1", "C2,1", "C3,1", "C4,1", "C4,2", "C5,2", "C4,2", "C4,3", "C3,3",
    "C2,3", "C2,4", "C2,5"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0002654059999827041}
rows: 5
cols: 5
obstacles: ['C1,4', 'C3,2', 'C3,4', 'C3,5', 'C5,1']
goals: ['C1,1', 'C2,5', 'C4,1', 'C5,2']
start: C1,2
