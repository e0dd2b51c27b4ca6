task: gridworld
id: t2_18
tier: 2
seed: 5200023
reference: {answer: '["C4,4", "C4,3", "C4,4", "C3,4", "C2,4", "C2,3"]', cost: 5.0, lower_bound: 5.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.00021493399998462337}
rows: 4
cols: 5
obstacles: ['C2,1', 'C2,2', 'C3,1', 'C3,3', 'C4,2']
goals: ['C2,3', 'C2,4', 'C3,4', 'C4,3']
start: C4,4
