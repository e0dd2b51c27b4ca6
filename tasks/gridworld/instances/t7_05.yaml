task: gridworld
id: t7_05
tier: 7
seed: 5700007
reference: {answer: '["C5,7", "C4,7", "C3,7", "C3,6", "C2,6", "C1,6", "C2,6", "C2,5", "C2,4", "C2,3",
    "C3,3", "C3,2", "C4,2", "C5,2", "C5,1"]', cost: 14.0, lower_bound: 14.0, bound_method: 'exact: BFS
    distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.001107745000012983}
rows: 6
cols: 7
obstacles: ['C1,1', 'C1,5', 'C2,2', 'C3,1', 'C4,1', 'C4,4', 'C5,4', 'C5,5', 'C6,1', 'C6,2']
goals: ['C1,6', 'C2,4', 'C2,5', 'C3,2', 'C3,3', 'C3,7', 'C5,1']
start: C5,7
