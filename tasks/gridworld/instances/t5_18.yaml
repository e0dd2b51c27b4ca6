task: gridworld
id: t5_18
tier: 5
seed: 5500055
reference: {answer: '["C4,5", "C4,4", "C4,3", "C3,3", "C2,3", "C2,2", "C2,1", "C2,2", "C2,3", "C1,3",
    "C1,4", "C2,4", "C3,4", "C3,5", "C3,6", "C2,6"]', cost: 15.0, lower_bound: 15.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0015136309999661535}
rows: 5
cols: 6
obstacles: ['C1,2', 'C1,5', 'C1,6', 'C2,5', 'C3,1', 'C3,2', 'C4,2', 'C5,1', 'C5,3', 'C5,5']
goals: ['C1,3', 'C1,4', 'C2,1', 'C2,6', 'C3,3', 'C3,5', 'C4,3']
start: C4,5
