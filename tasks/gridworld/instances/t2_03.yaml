task: gridworld
id: t2_03
tier: 2
seed: 5200004
reference: {answer: '["C2,2", "C3,2", "C4,2", "C4,1", "C4,2", "C3,2", "C3,3", "C3,4", "C4,4", "C4,5",
    "C3,5", "C2,5"]', cost: 11.0, lower_bound: 11.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00023251300001447817}
rows: 4
cols: 5
obstacles: ['C1,4', 'C2,1', 'C2,3', 'C3,1', 'C4,3']
goals: ['C2,5', 'C3,5', 'C4,1', 'C4,5']
start: C2,2
