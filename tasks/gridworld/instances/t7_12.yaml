task: gridworld
id: t7_12
tier: 7
seed: 5700015
reference: {answer: '["C4,3", "C4,4", "C5,4", "C6,4", "C6,3", "C6,2", "C5,2", "C4,2", "C3,2", "C2,2",
    "C1,2", "C1,1"]', cost: 11.0, lower_bound: 11.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0012698030000137805}
rows: 6
cols: 7
obstacles: ['C1,3', 'C1,7', 'C2,3', 'C3,5', 'C4,7', 'C5,3', 'C5,7', 'C6,1', 'C6,5', 'C6,7']
goals: ['C1,1', 'C1,2', 'C2,2', 'C3,2', 'C4,4', 'C6,3', 'C6,4']
start: C4,3
