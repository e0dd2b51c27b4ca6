task: gridworld
id: t2_14
tier: 2
seed: 5200019
reference: {answer: '["C2,4", "C2,5", "C2,4", "C1,4", "C1,3", "C1,2", "C2,2", "C2,1", "C3,1", "C4,1"]',
  cost: 9.0, lower_bound: 9.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.00023372099997232}
rows: 4
cols: 5
obstacles: ['C1,1', 'C3,5', 'C4,2', 'C4,3', 'C4,4']
goals: ['C1,2', 'C1,4', 'C2,5', 'C4,1']
start: C2,4
