task: gridworld
id: t4_17
tier: 4
seed: 5400043
reference: {answer: '["C4,4", "C5,4", "C5,5", "C5,4", "C5,3", "C5,2", "C5,1", "C4,1", "C3,1", "C3,2",
    "C2,2", "C2,3", "C1,3", "C1,4", "C1,5", "C2,5"]', cost: 15.0, lower_bound: 15.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00048243600002706444}
rows: 5
cols: 5
obstacles: ['C1,1', 'C1,2', 'C2,1', 'C2,4', 'C3,3', 'C3,5', 'C4,2', 'C4,5']
goals: ['C1,5', 'C2,5', 'C3,1', 'C5,1', 'C5,2', 'C5,5']
start: C4,4
