task: gridworld
id: t5_09
tier: 5
seed: 5500021
reference: {answer: '["C3,2", "C3,1", "C2,1", "C2,2", "C1,2", "C1,3", "C1,4", "C2,4", "C2,5", "C2,6",
    "C3,6", "C3,5", "C4,5", "C5,5", "C5,6"]', cost: 14.0, lower_bound: 14.0, bound_method: 'exact: BFS
    distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0015392779999956474}
rows: 5
cols: 6
obstacles: ['C1,1', 'C1,5', 'C1,6', 'C2,3', 'C4,1', 'C4,4', 'C4,6', 'C5,1', 'C5,2', 'C5,4']
goals: ['C1,3', 'C1,4', 'C3,1', 'C3,5', 'C3,6', 'C4,5', 'C5,6']
start: C3,2
