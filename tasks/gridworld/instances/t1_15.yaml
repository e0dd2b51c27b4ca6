task: gridworld
id: t1_15
tier: 1
seed: 5100021
reference: {answer: '["C3,3", "C3,2", "C4,2", "C3,2", "C3,1", "C2,1"]', cost: 5.0, lower_bound: 5.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0003191469999705987}
rows: 4
cols: 4
obstacles: ['C1,2', 'C1,3', 'C2,4', 'C3,4', 'C4,3']
goals: ['C2,1', 'C3,1', 'C3,2', 'C4,2']
start: C3,3
