task: gridworld
id: t5_08
tier: 5
seed: 5500020
reference: {answer: '["C3,5", "C4,5", "C4,6", "C3,6", "C2,6", "C1,6", "C1,5", "C1,4", "C1,3", "C2,3",
    "C1,3", "C1,2", "C1,1"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0016237169999726575}
rows: 5
cols: 6
obstacles: ['C2,1', 'C2,2', 'C2,4', 'C3,1', 'C3,2', 'C5,1', 'C5,2', 'C5,3', 'C5,4', 'C5,5']
goals: ['C1,1', 'C1,3', 'C1,5', 'C1,6', 'C2,3', 'C4,5', 'C4,6']
start: C3,5
