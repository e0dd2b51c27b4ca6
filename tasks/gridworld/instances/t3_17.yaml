task: gridworld
id: t3_17
tier: 3
seed: 5300021
reference: {answer: '["C2,5", "C3,5", "C4,5", "C5,5", "C5,4", "C5,3", "C5,2", "C5,1", "C5,2", "C4,2",
    "C3,2", "C2,2", "C1,2"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0003874419999760903}
rows: 5
cols: 5
obstacles: ['C1,1', 'C2,3', 'C3,3', 'C4,1', 'C4,4']
goals: ['C1,2', 'C3,2', 'C5,1', 'C5,4']
start: C2,5
