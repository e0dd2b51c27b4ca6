task: gridworld
id: t3_05
tier: 3
seed: 5300007
reference: {answer: '["C1,3", "C1,2", "C2,2", "C2,1", "C3,1", "C3,2", "C3,3", "C3,4", "C2,4", "C2,5",
    "C1,5"]', cost: 10.0, lower_bound: 10.0, bound_method: 'exact: BFS distances + subset DP over goals
    (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00038900800001329117}
rows: 5
cols: 5
obstacles: ['C1,1', 'C1,4', 'C2,3', 'C3,5', 'C5,1']
goals: ['C1,5', 'C2,1', 'C2,4', 'C3,1']
start: C1,3
