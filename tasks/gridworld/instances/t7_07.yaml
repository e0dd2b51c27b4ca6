task: gridworld
id: t7_07
tier: 7
seed: 5700009
reference: {answer: '["C3,2", "C3,1", "C4,1", "C5,1", "C4,1", "C4,2", "C4,3", "C4,4", "C5,4", "C6,4",
    "C6,5", "C5,5", "C5,6", "C5,7", "C6,7", "C5,7", "C4,7", "C4,6", "C4,5", "C3,5", "C3,6", "C2,6", "C1,6",
    "C1,5", "C1,4"]', cost: 24.0, lower_bound: 24.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0010429100000237668}
rows: 6
cols: 7
obstacles: ['C2,1', 'C2,3', 'C2,5', 'C3,3', 'C3,4', 'C5,2', 'C5,3', 'C6,2', 'C6,3', 'C6,6']
goals: ['C1,4', 'C4,4', 'C4,5', 'C5,1', 'C6,4', 'C6,5', 'C6,7']
start: C3,2
