task: gridworld
id: t6_16
tier: 6
seed: 5600029
reference: {answer: '["C1,1", "C1,2", "C2,2", "C3,2", "C3,1", "C4,1", "C5,1", "C6,1", "C6,2", "C6,3",
    "C6,4", "C5,4", "C4,4", "C4,5", "C4,6", "C4,5", "C3,5", "C2,5", "C2,6"]', cost: 18.0, lower_bound: 18.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.000997006999966743}
rows: 6
cols: 6
obstacles: ['C1,5', 'C2,1', 'C2,4', 'C3,3', 'C3,6', 'C4,2', 'C5,2', 'C5,3', 'C5,6', 'C6,6']
goals: ['C1,2', 'C2,6', 'C3,1', 'C4,5', 'C4,6', 'C5,4', 'C6,4']
start: C1,1
