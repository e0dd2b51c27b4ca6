task: gridworld
id: t5_03
tier: 5
seed: 5500009
reference: {answer: '["C3,1", "C3,2", "C4,2", "C5,2", "C5,1", "C5,2", "C5,3", "C5,4", "C5,5", "C5,6",
    "C5,5", "C4,5", "C3,5", "C3,4", "C2,4", "C1,4"]', cost: 15.0, lower_bound: 15.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0010026030000176434}
rows: 5
cols: 6
obstacles: ['C1,1', 'C1,3', 'C2,1', 'C2,2', 'C2,3', 'C3,3', 'C3,6', 'C4,1', 'C4,3', 'C4,6']
goals: ['C1,4', 'C3,2', 'C3,5', 'C4,5', 'C5,1', 'C5,5', 'C5,6']
start: C3,1
