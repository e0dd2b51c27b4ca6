task: gridworld
id: t6_02
tier: 6
seed: 5600005
reference: {answer: '["C6,4", "C5,4", "C5,3", "C5,2", "C6,2", "C5,2", "C4,2", "C4,1", "C4,2", "C4,3",
    "C3,3", "C2,3", "C2,4", "C2,5", "C3,5", "C4,5", "C5,5", "C5,6", "C6,6"]', cost: 18.0, lower_bound: 18.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0009817769999926895}
rows: 6
cols: 6
obstacles: ['C1,1', 'C1,2', 'C1,5', 'C2,1', 'C3,1', 'C3,2', 'C3,6', 'C4,6', 'C6,3', 'C6,5']
goals: ['C2,5', 'C4,1', 'C4,2', 'C5,3', 'C5,6', 'C6,2', 'C6,6']
start: C6,4
