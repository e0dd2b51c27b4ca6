task: gridworld
id: t6_19
tier: 6
seed: 5600035
reference: {answer: '["C4,4", "C4,5", "C5,5", "C6,5", "C6,4", "C6,5", "C5,5", "C4,5", "C3,5", "C3,6",
    "C2,6", "C2,5", "C2,4", "C3,4", "C3,3", "C4,3", "C5,3", "C4,3", "C4,2", "C4,1", "C3,1", "C2,1", "C2,2",
    "C1,2"]', cost: 23.0, lower_bound: 23.0, bound_method: 'exact: BFS distances + subset DP over goals
    (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0008945820000008098}
rows: 6
cols: 6
obstacles: ['C1,1', 'C1,4', 'C2,3', 'C3,2', 'C5,1', 'C5,2', 'C5,4', 'C6,1', 'C6,2', 'C6,3']
goals: ['C1,2', 'C2,6', 'C3,6', 'C4,2', 'C4,5', 'C5,3', 'C6,4']
start: C4,4
