task: gridworld
id: t6_13
tier: 6
seed: 5600021
reference: {answer: '["C4,2", "C4,3", "C5,3", "C6,3", "C6,4", "C6,3", "C5,3", "C4,3", "C3,3", "C2,3",
    "C2,4", "C2,5", "C2,6"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0009407309999573954}
rows: 6
cols: 6
obstacles: ['C1,6', 'C3,1', 'C3,2', 'C3,4', 'C4,4', 'C4,5', 'C5,2', 'C5,4', 'C5,5', 'C6,1']
goals: ['C2,3', 'C2,4', 'C2,6', 'C4,3', 'C5,3', 'C6,3', 'C6,4']
start: C4,2
