task: gridworld
id: t2_15
tier: 2
seed: 5200020
reference: {answer: '["C2,2", "C1,2", "C1,3", "C1,4", "C1,5", "C2,5", "C1,5", "C1,4", "C1,3", "C1,2",
    "C1,1", "C2,1", "C3,1", "C4,1", "C4,2", "C4,3", "C3,3"]', cost: 16.0, lower_bound: 16.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00028747800001838186}
rows: 4
cols: 5
obstacles: ['C2,3', 'C2,4', 'C3,2', 'C3,4', 'C4,4']
goals: ['C1,3', 'C2,1', 'C2,5', 'C3,3']
start: C2,2
