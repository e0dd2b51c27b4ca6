task: gridworld
id: t6_17
tier: 6
seed: 5600033
reference: {answer: '["C3,3", "C4,3", "C4,4", "C5,4", "C5,5", "C5,6", "C4,6", "C3,6", "C4,6", "C5,6",
    "C5,5", "C5,4", "C5,3", "C6,3", "C6,2", "C6,1", "C5,1", "C4,1", "C3,1", "C2,1", "C2,2", "C1,2", "C1,3",
    "C1,4", "C2,4"]', cost: 24.0, lower_bound: 24.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0008917750000136948}
rows: 6
cols: 6
obstacles: ['C1,5', 'C2,3', 'C2,6', 'C3,2', 'C3,4', 'C3,5', 'C4,5', 'C5,2', 'C6,5', 'C6,6']
goals: ['C2,2', 'C2,4', 'C3,1', 'C3,6', 'C4,6', 'C5,1', 'C6,3']
start: C3,3
