task: gridworld
id: t5_14
tier: 5
seed: 5500044
reference: {answer: '["C4,5", "C3,5", "C2,5", "C2,4", "C3,4", "C4,4", "C5,4", "C5,3", "C5,2", "C5,1",
    "C4,1"]', cost: 10.0, lower_bound: 10.0, bound_method: 'exact: BFS distances + subset DP over goals
    (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0013998649999962254}
rows: 5
cols: 6
obstacles: ['C1,1', 'C1,4', 'C2,1', 'C2,3', 'C2,6', 'C3,6', 'C4,2', 'C4,3', 'C4,6', 'C5,6']
goals: ['C2,5', 'C3,5', 'C4,1', 'C4,4', 'C5,2', 'C5,3', 'C5,4']
start: C4,5
