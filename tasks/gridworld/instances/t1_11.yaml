task: gridworld
id: t1_11
tier: 1
seed: 5100016
reference: {answer: '["C3,4", "C3,3", "C4,3", "C4,2", "C4,1", "C3,1"]', cost: 5.0, lower_bound: 5.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00029440700001259756}
rows: 4
cols: 4
obstacles: ['C1,1', 'C1,3', 'C2,1', 'C2,4', 'C4,4']
goals: ['C3,1', 'C3,3', 'C4,1', 'C4,3']
start: C3,4
