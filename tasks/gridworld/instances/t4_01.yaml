task: gridworld
id: t4_01
tier: 4
seed: 5400008
reference: {answer: '["C4,4", "C4,5", "C3,5", "C4,5", "C4,4", "C4,3", "C3,3", "C3,2", "C3,1", "C4,1",
    "C4,2", "C5,2"]', cost: 11.0, lower_bound: 11.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0005353500000069289}
rows: 5
cols: 5
obstacles: ['C1,2', 'C2,1', 'C2,2', 'C2,3', 'C2,4', 'C2,5', 'C3,4', 'C5,4']
goals: ['C3,1', 'C3,3', 'C3,5', 'C4,1', 'C4,2', 'C5,2']
start: C4,4
