task: gridworld
id: t5_13
tier: 5
seed: 5500041
reference: {answer: '["C3,5", "C4,5", "C4,4", "C4,3", "C4,2", "C4,1", "C3,1", "C3,2", "C2,2", "C2,3",
    "C2,4", "C2,3", "C2,2", "C1,2", "C1,1"]', cost: 14.0, lower_bound: 14.0, bound_method: 'exact: BFS
    distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0012202620000039133}
rows: 5
cols: 6
obstacles: ['C1,3', 'C1,5', 'C1,6', 'C2,1', 'C2,5', 'C2,6', 'C5,1', 'C5,2', 'C5,3', 'C5,6']
goals: ['C1,1', 'C2,4', 'C3,1', 'C4,1', 'C4,2', 'C4,3', 'C4,5']
start: C3,5
