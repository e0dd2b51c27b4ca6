task: gridworld
id: t6_09
tier: 6
seed: 5600015
reference: {answer: '["C4,3", "C5,3", "C5,2", "C5,3", "C5,4", "C5,5", "C4,5", "C3,5", "C3,4", "C2,4",
    "C2,3", "C2,2", "C3,2", "C3,1", "C2,1"]', cost: 14.0, lower_bound: 14.0, bound_method: 'exact: BFS
    distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0012076159999878655}
rows: 6
cols: 6
obstacles: ['C1,4', 'C1,6', 'C4,1', 'C4,2', 'C4,4', 'C5,1', 'C5,6', 'C6,2', 'C6,3', 'C6,5']
goals: ['C2,1', 'C2,3', 'C2,4', 'C3,1', 'C3,2', 'C5,2', 'C5,5']
start: C4,3
