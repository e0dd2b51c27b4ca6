task: gridworld
id: t5_04
tier: 5
seed: 5500010
reference: {answer: '["C1,1", "C1,2", "C2,2", "C2,3", "C3,3", "C4,3", "C3,3", "C2,3", "C2,4", "C2,5",
    "C1,5", "C1,6", "C2,6", "C3,6"]', cost: 13.0, lower_bound: 13.0, bound_method: 'exact: BFS distances
    + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0009661090000463446}
rows: 5
cols: 6
obstacles: ['C1,4', 'C2,1', 'C3,2', 'C3,5', 'C4,4', 'C4,6', 'C5,2', 'C5,3', 'C5,4', 'C5,5']
goals: ['C1,5', 'C1,6', 'C2,2', 'C2,3', 'C2,6', 'C3,6', 'C4,3']
start: C1,1
