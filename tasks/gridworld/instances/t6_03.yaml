task: gridworld
id: t6_03
tier: 6
seed: 5600006
reference: {answer: '["C1,5", "C2,5", "C3,5", "C4,5", "C5,5", "C5,4", "C6,4", "C6,3", "C5,3", "C4,3",
    "C4,4", "C4,3", "C3,3", "C3,2", "C2,2", "C1,2", "C1,3"]', cost: 16.0, lower_bound: 16.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.001102064999997765}
rows: 6
cols: 6
obstacles: ['C1,4', 'C2,1', 'C2,3', 'C2,4', 'C2,6', 'C3,4', 'C4,2', 'C4,6', 'C5,1', 'C6,5']
goals: ['C1,3', 'C3,2', 'C4,4', 'C4,5', 'C5,5', 'C6,3', 'C6,4']
start: C1,5
