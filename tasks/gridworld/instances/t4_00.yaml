task: gridworld
id: t4_00
tier: 4
seed: 5400005
reference: {answer: '["C1,2", "C1,1", "C1,2", "C1,3", "C2,3", "C2,4", "C3,4", "C4,4", "C5,4", "C4,4",
    "C3,4", "C3,5", "C3,4", "C3,3", "C3,2", "C3,1", "C4,1", "C5,1"]', cost: 17.0, lower_bound: 17.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0004721139999901425}
rows: 5
cols: 5
obstacles: ['C1,4', 'C1,5', 'C2,1', 'C2,2', 'C4,3', 'C4,5', 'C5,2', 'C5,3']
goals: ['C1,1', 'C1,3', 'C3,5', 'C4,1', 'C5,1', 'C5,4']
start: C1,2
