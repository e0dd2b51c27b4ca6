task: gridworld
id: t3_13
tier: 3
seed: 5300016
reference: {answer: '["C3,2", "C2,2", "C3,2", "C3,3", "C4,3", "C5,3", "C4,3", "C4,4", "C4,5", "C3,5",
    "C2,5"]', cost: 10.0, lower_bound: 10.0, bound_method: 'exact: BFS distances + subset DP over goals
    (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00025222700003268983}
rows: 5
cols: 5
obstacles: ['C1,5', 'C2,1', 'C2,3', 'C5,2', 'C5,5']
goals: ['C2,2', 'C2,5', 'C4,5', 'C5,3']
start: C3,2
