task: gridworld
id: t3_06
tier: 3
seed: 5300008
reference: {answer: '["C1,3", "C2,3", "C3,3", "C3,4", "C2,4", "C1,4", "C1,5", "C1,4", "C1,3", "C1,2",
    "C1,1"]', cost: 10.0, lower_bound: 10.0, bound_method: 'exact: BFS distances + subset DP over goals
    (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0002500310000073114}
rows: 5
cols: 5
obstacles: ['C2,5', 'C3,2', 'C5,1', 'C5,2', 'C5,4']
goals: ['C1,1', 'C1,5', 'C3,3', 'C3,4']
start: C1,3
