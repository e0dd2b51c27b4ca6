task: gridworld
id: t3_00
tier: 3
seed: 5300001
reference: {answer: '["C5,4", "C5,3", "C4,3", "C4,2", "C4,1", "C5,1", "C4,1", "C3,1", "C2,1", "C2,2",
    "C2,3", "C2,4", "C3,4"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00025131799998234783}
rows: 5
cols: 5
obstacles: ['C1,3', 'C2,5', 'C3,3', 'C4,4', 'C5,2']
goals: ['C3,1', 'C3,4', 'C4,2', 'C5,1']
start: C5,4
