task: gridworld
id: t6_08
tier: 6
seed: 5600014
reference: {answer: '["C4,2", "C3,2", "C3,3", "C2,3", "C1,3", "C2,3", "C2,4", "C3,4", "C4,4", "C4,5",
    "C5,5", "C5,6", "C6,6"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00104306599996562}
rows: 6
cols: 6
obstacles: ['C1,1', 'C1,4', 'C2,5', 'C4,3', 'C4,6', 'C5,1', 'C5,2', 'C5,3', 'C6,4', 'C6,5']
goals: ['C1,3', 'C2,3', 'C2,4', 'C3,3', 'C4,4', 'C5,6', 'C6,6']
start: C4,2
