task: gridworld
id: t3_09
tier: 3
seed: 5300012
reference: {answer: '["C5,2", "C4,2", "C3,2", "C2,2", "C2,3", "C2,2", "C1,2", "C1,1", "C1,2", "C1,3",
    "C1,4", "C1,5", "C2,5"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0002516889999810701}
rows: 5
cols: 5
obstacles: ['C2,4', 'C3,4', 'C4,1', 'C4,4', 'C5,3']
goals: ['C1,1', 'C1,2', 'C2,3', 'C2,5']
start: C5,2
