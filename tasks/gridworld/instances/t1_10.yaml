task: gridworld
id: t1_10
tier: 1
seed: 5100014
reference: {answer: '["C4,3", "C3,3", "C3,4", "C3,3", "C3,2", "C3,1"]', cost: 5.0, lower_bound: 5.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00019492300003776108}
rows: 4
cols: 4
obstacles: ['C1,2', 'C1,4', 'C2,4', 'C4,1', 'C4,4']
goals: ['C3,1', 'C3,2', 'C3,3', 'C3,4']
start: C4,3
