task: gridworld
id: t4_11
tier: 4
seed: 5400028
reference: {answer: '["C3,4", "C2,4", "C2,3", "C1,3", "C2,3", "C2,4", "C3,4", "C3,5", "C4,5", "C4,4",
    "C4,3", "C4,2", "C4,1"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00046042500002840825}
rows: 5
cols: 5
obstacles: ['C1,1', 'C1,5', 'C2,1', 'C3,2', 'C3,3', 'C5,3', 'C5,4', 'C5,5']
goals: ['C1,3', 'C2,3', 'C2,4', 'C4,1', 'C4,2', 'C4,5']
start: C3,4
