task: gridworld
id: t7_11
tier: 7
seed: 5700013
reference: {answer: '["C6,5", "C5,5", "C5,4", "C5,3", "C4,3", "C4,2", "C3,2", "C3,3", "C2,3", "C1,3",
    "C2,3", "C2,4", "C2,5", "C2,6", "C1,6", "C1,7", "C2,7", "C3,7", "C4,7"]', cost: 18.0, lower_bound: 18.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.001008545999980015}
rows: 6
cols: 7
obstacles: ['C1,4', 'C1,5', 'C2,2', 'C3,4', 'C3,5', 'C4,4', 'C4,5', 'C6,1', 'C6,3', 'C6,4']
goals: ['C1,3', 'C1,7', 'C3,3', 'C4,2', 'C4,3', 'C4,7', 'C5,4']
start: C6,5
