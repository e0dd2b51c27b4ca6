task: gridworld
id: t3_02
tier: 3
seed: 5300003
reference: {answer: '["C3,4", "C2,4", "C1,4", "C1,5", "C1,4", "C1,3", "C1,2", "C2,2", "C2,1", "C3,1",
    "C4,1", "C5,1"]', cost: 11.0, lower_bound: 11.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.000245753000001514}
rows: 5
cols: 5
obstacles: ['C1,1', 'C2,3', 'C2,5', 'C4,3', 'C4,5']
goals: ['C1,5', 'C2,2', 'C3,1', 'C5,1']
start: C3,4
