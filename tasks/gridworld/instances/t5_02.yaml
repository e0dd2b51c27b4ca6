task: gridworld
id: t5_02
tier: 5
seed: 5500006
reference: {answer: '["C2,3", "C3,3", "C3,2", "C4,2", "C5,2", "C5,3", "C5,4", "C4,4", "C3,4", "C2,4",
    "C2,3", "C1,3", "C1,2", "C1,1"]', cost: 13.0, lower_bound: 13.0, bound_method: 'exact: BFS distances
    + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0008789540000293528}
rows: 5
cols: 6
obstacles: ['C1,5', 'C1,6', 'C2,2', 'C2,5', 'C2,6', 'C3,1', 'C3,5', 'C4,1', 'C4,6', 'C5,5']
goals: ['C1,1', 'C1,3', 'C2,4', 'C3,2', 'C4,4', 'C5,3', 'C5,4']
start: C2,3
