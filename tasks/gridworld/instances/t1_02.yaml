task: gridworld
id: t1_02
tier: 1
seed: 5100004
reference: {answer: '["C3,1", "C4,1", "C4,2", "C4,3", "C4,4", "C3,4", "C4,4", "C4,3", "C4,2", "C3,2",
    "C2,2", "C1,2", "C1,3"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00025716200002534606}
rows: 4
cols: 4
obstacles: ['C1,1', 'C1,4', 'C2,1', 'C2,4', 'C3,3']
goals: ['C1,3', 'C3,4', 'C4,1', 'C4,2']
start: C3,1
