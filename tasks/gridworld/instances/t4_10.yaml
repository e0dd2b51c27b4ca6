task: gridworld
id: t4_10
tier: 4
seed: 5400027
reference: {answer: '["C4,3", "C4,4", "C5,4", "C4,4", "C3,4", "C2,4", "C1,4", "C1,5", "C1,4", "C2,4",
    "C2,3", "C2,2", "C3,2", "C3,1", "C2,1", "C2,2", "C1,2"]', cost: 16.0, lower_bound: 16.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0005111419999934697}
rows: 5
cols: 5
obstacles: ['C1,1', 'C1,3', 'C2,5', 'C3,3', 'C4,1', 'C4,2', 'C5,1', 'C5,5']
goals: ['C1,2', 'C1,5', 'C2,1', 'C3,2', 'C3,4', 'C5,4']
start: C4,3
