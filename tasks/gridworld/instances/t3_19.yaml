task: gridworld
id: t3_19
tier: 3
seed: 5300023
reference: {answer: '["C1,1", "C1,2", "C2,2", "C3,2", "C4,2", "C4,3"]', cost: 5.0, lower_bound: 5.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0002394919999915146}
rows: 5
cols: 5
obstacles: ['C1,3', 'C1,5', 'C2,1', 'C4,1', 'C5,3']
goals: ['C1,2', 'C2,2', 'C4,2', 'C4,3']
start: C1,1
