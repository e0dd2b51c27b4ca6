task: gridworld
id: t2_08
tier: 2
seed: 5200011
reference: {answer: '["C1,5", "C2,5", "C3,5", "C4,5", "C3,5", "C2,5", "C2,4", "C2,3", "C2,2", "C3,2",
    "C3,1", "C2,1", "C1,1"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0002178290000074412}
rows: 4
cols: 5
obstacles: ['C1,2', 'C1,3', 'C3,3', 'C3,4', 'C4,4']
goals: ['C1,1', 'C2,5', 'C3,2', 'C4,5']
start: C1,5
