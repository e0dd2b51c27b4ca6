task: gridworld
id: t1_14
tier: 1
seed: 5100019
reference: {answer: '["C4,3", "C4,4", "C4,3", "C4,2", "C4,1", "C3,1", "C3,2"]', cost: 6.0, lower_bound: 6.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00020125200001075427}
rows: 4
cols: 4
obstacles: ['C1,1', 'C1,2', 'C2,2', 'C2,3', 'C3,3']
goals: ['C3,2', 'C4,1', 'C4,2', 'C4,4']
start: C4,3
