task: gridworld
id: t6_07
tier: 6
seed: 5600013
reference: {answer: '["C3,4", "C2,4", "C1,4", "C2,4", "C2,3", "C2,2", "C1,2", "C1,1", "C1,2", "C2,2",
    "C3,2", "C3,1", "C4,1", "C4,2", "C4,3", "C4,4", "C5,4", "C5,5", "C5,6"]', cost: 18.0, lower_bound: 18.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0009485289999702218}
rows: 6
cols: 6
obstacles: ['C1,3', 'C2,1', 'C3,3', 'C3,6', 'C4,6', 'C5,1', 'C5,2', 'C5,3', 'C6,1', 'C6,3']
goals: ['C1,1', 'C1,2', 'C1,4', 'C4,1', 'C4,3', 'C5,5', 'C5,6']
start: C3,4
