task: gridworld
id: t3_12
tier: 3
seed: 5300015
reference: {answer: '["C3,2", "C3,3", "C4,3", "C5,3", "C5,2", "C5,3", "C4,3", "C3,3", "C2,3", "C1,3",
    "C1,4", "C1,5"]', cost: 11.0, lower_bound: 11.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00024900500000057946}
rows: 5
cols: 5
obstacles: ['C2,1', 'C2,4', 'C4,1', 'C4,2', 'C4,4']
goals: ['C1,5', 'C2,3', 'C5,2', 'C5,3']
start: C3,2
