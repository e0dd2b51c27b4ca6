task: gridworld
id: t5_15
tier: 5
seed: 5500046
reference: {answer: '["C5,5", "C4,5", "C4,6", "C4,5", "C5,5", "C5,4", "C5,3", "C4,3", "C4,2", "C3,2",
    "C2,2", "C2,1", "C2,2", "C2,3", "C1,3"]', cost: 14.0, lower_bound: 14.0, bound_method: 'exact: BFS
    distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0015649120000489347}
rows: 5
cols: 6
obstacles: ['C1,6', 'C2,4', 'C2,5', 'C2,6', 'C3,3', 'C3,5', 'C4,4', 'C5,1', 'C5,2', 'C5,6']
goals: ['C1,3', 'C2,1', 'C2,2', 'C2,3', 'C3,2', 'C4,5', 'C4,6']
start: C5,5
