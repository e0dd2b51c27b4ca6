task: gridworld
id: t4_05
tier: 4
seed: 5400018
reference: {answer: '["C3,5", "C3,4", "C3,3", "C2,3", "C1,3", "C2,3", "C2,2", "C2,1", "C1,1", "C2,1",
    "C2,2", "C3,2", "C4,2", "C5,2", "C5,3"]', cost: 14.0, lower_bound: 14.0, bound_method: 'exact: BFS
    distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00047132500003499445}
rows: 5
cols: 5
obstacles: ['C1,2', 'C1,4', 'C1,5', 'C2,4', 'C4,1', 'C4,3', 'C4,4', 'C4,5']
goals: ['C1,1', 'C1,3', 'C2,1', 'C3,2', 'C5,2', 'C5,3']
start: C3,5
