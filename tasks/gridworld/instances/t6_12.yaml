task: gridworld
id: t6_12
tier: 6
seed: 5600018
reference: {answer: '["C4,3", "C4,4", "C4,5", "C5,5", "C6,5", "C6,4", "C6,3", "C6,2", "C6,1", "C5,1",
    "C4,1", "C3,1", "C2,1", "C1,1", "C1,2", "C1,3", "C1,4", "C1,5"]', cost: 17.0, lower_bound: 17.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0009966149999627305}
rows: 6
cols: 6
obstacles: ['C1,6', 'C2,2', 'C2,3', 'C3,2', 'C3,4', 'C3,6', 'C4,2', 'C5,2', 'C5,4', 'C6,6']
goals: ['C1,1', 'C1,4', 'C1,5', 'C2,1', 'C5,1', 'C5,5', 'C6,5']
start: C4,3
