task: gridworld
id: t4_14
tier: 4
seed: 5400031
reference: {answer: '["C5,5", "C5,4", "C5,3", "C4,3", "C4,4", "C4,3", "C4,2", "C3,2", "C3,1", "C2,1",
    "C1,1", "C1,2", "C1,3", "C1,4", "C1,5"]', cost: 14.0, lower_bound: 14.0, bound_method: 'exact: BFS
    distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0004693909999673451}
rows: 5
cols: 5
obstacles: ['C2,2', 'C2,3', 'C2,5', 'C3,3', 'C3,4', 'C4,1', 'C5,1', 'C5,2']
goals: ['C1,1', 'C1,2', 'C1,4', 'C1,5', 'C4,4', 'C5,3']
start: C5,5
