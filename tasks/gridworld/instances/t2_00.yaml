task: gridworld
id: t2_00
tier: 2
seed: 5200001
reference: {answer: '["C1,1", "C1,2", "C2,2", "C2,3", "C2,4", "C2,3", "C3,3", "C4,3", "C4,4", "C4,3",
    "C4,2", "C4,1"]', cost: 11.0, lower_bound: 11.0, bound_method: 'exact: BFS distances + subset DP over
    goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00022585300001765063}
rows: 4
cols: 5
obstacles: ['C2,1', 'C3,1', 'C3,2', 'C3,4', 'C4,5']
goals: ['C2,2', 'C2,4', 'C4,1', 'C4,4']
start: C1,1
