task: gridworld
id: t3_14
tier: 3
seed: 5300017
reference: {answer: '["C1,3", "C1,2", "C1,1", "C2,1", "C3,1", "C2,1", "C2,2", "C2,3", "C3,3", "C4,3",
    "C5,3", "C5,4"]', cost: 11.0, lower_bound: 11.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0002485219999925903}
rows: 5
cols: 5
obstacles: ['C1,4', 'C2,5', 'C3,2', 'C4,1', 'C4,5']
goals: ['C2,1', 'C3,1', 'C3,3', 'C5,4']
start: C1,3
