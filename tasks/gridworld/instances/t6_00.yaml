task: gridworld
id: t6_00
tier: 6
seed: 5600001
reference: {answer: '["C3,1", "C4,1", "C4,2", "C5,2", "C6,2", "C6,3", "C6,4", "C5,4", "C5,5", "C6,5",
    "C6,6", "C5,6", "C4,6"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00142460500001107}
rows: 6
cols: 6
obstacles: ['C1,1', 'C1,6', 'C2,5', 'C2,6', 'C3,3', 'C3,4', 'C3,5', 'C4,4', 'C5,3', 'C6,1']
goals: ['C4,1', 'C4,6', 'C5,2', 'C5,4', 'C5,6', 'C6,5', 'C6,6']
start: C3,1
