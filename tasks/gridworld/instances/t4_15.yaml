task: gridworld
id: t4_15
tier: 4
seed: 5400035
reference: {answer: '["C2,4", "C1,4", "C2,4", "C2,3", "C2,2", "C1,2", "C2,2", "C3,2", "C4,2", "C4,1",
    "C5,1", "C4,1", "C4,2", "C4,3", "C5,3", "C4,3", "C4,4", "C4,5"]', cost: 17.0, lower_bound: 17.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0006246479999845178}
rows: 5
cols: 5
obstacles: ['C1,1', 'C1,3', 'C1,5', 'C3,1', 'C3,4', 'C3,5', 'C5,2', 'C5,5']
goals: ['C1,2', 'C1,4', 'C4,3', 'C4,5', 'C5,1', 'C5,3']
start: C2,4
