task: gridworld
id: t7_09
tier: 7
seed: 5700011
reference: {answer: '["C3,2", "C3,1", "C4,1", "C5,1", "C6,1", "C6,2", "C6,3", "C6,4", "C6,5", "C6,6",
    "C5,6", "C6,6", "C6,5", "C6,4", "C5,4", "C4,4", "C4,5", "C3,5", "C3,6", "C2,6", "C1,6", "C1,7", "C2,7",
    "C3,7", "C4,7"]', cost: 24.0, lower_bound: 24.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0010643299999628653}
rows: 6
cols: 7
obstacles: ['C1,1', 'C1,2', 'C1,3', 'C1,4', 'C2,5', 'C3,4', 'C4,6', 'C5,2', 'C5,5', 'C5,7']
goals: ['C1,7', 'C2,6', 'C3,6', 'C4,5', 'C4,7', 'C5,6', 'C6,1']
start: C3,2
