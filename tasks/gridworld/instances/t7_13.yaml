task: gridworld
id: t7_13
tier: 7
seed: 5700016
reference: {answer: '["C5,2", "C5,1", "C4,1", "C5,1", "C6,1", "C6,2", "C6,3", "C6,4", "C6,5", "C5,5",
    "C5,6", "C4,6", "C3,6", "C2,6", "C2,7"]', cost: 14.0, lower_bound: 14.0, bound_method: 'exact: BFS
    distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0010259109999992688}
rows: 6
cols: 7
obstacles: ['C1,5', 'C1,6', 'C2,1', 'C2,2', 'C3,3', 'C3,4', 'C4,2', 'C4,4', 'C4,5', 'C5,3']
goals: ['C2,7', 'C3,6', 'C4,1', 'C5,1', 'C5,5', 'C6,1', 'C6,5']
start: C5,2
