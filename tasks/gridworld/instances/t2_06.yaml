task: gridworld
id: t2_06
tier: 2
seed: 5200008
reference: {answer: '["C1,4", "C1,5", "C1,4", "C2,4", "C3,4", "C3,5", "C3,4", "C3,3", "C3,2", "C2,2",
    "C1,2", "C1,1"]', cost: 11.0, lower_bound: 11.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00022316100000807637}
rows: 4
cols: 5
obstacles: ['C1,3', 'C2,1', 'C2,5', 'C4,2', 'C4,4']
goals: ['C1,1', 'C1,5', 'C3,4', 'C3,5']
start: C1,4
