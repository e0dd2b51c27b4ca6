task: gridworld
id: t6_04
tier: 6
seed: 5600009
reference: {answer: '["C4,6", "C5,6", "C4,6", "C3,6", "C2,6", "C2,5", "C1,5", "C1,4", "C1,3", "C1,2",
    "C2,2", "C2,1", "C1,1"]', cost: 12.0, lower_bound: 12.0, bound_method: 'exact: BFS distances + subset
    DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.001006533000008858}
rows: 6
cols: 6
obstacles: ['C2,4', 'C3,1', 'C3,3', 'C3,5', 'C4,1', 'C4,3', 'C5,5', 'C6,3', 'C6,5', 'C6,6']
goals: ['C1,1', 'C1,2', 'C1,3', 'C1,4', 'C2,1', 'C2,2', 'C5,6']
start: C4,6
