task: gridworld
id: t7_04
tier: 7
seed: 5700006
reference: {answer: '["C2,6", "C3,6", "C4,6", "C3,6", "C3,5", "C3,4", "C2,4", "C1,4", "C1,5", "C1,4",
    "C1,3", "C1,2", "C2,2", "C2,1", "C2,2", "C2,3", "C3,3", "C4,3", "C4,2", "C4,1"]', cost: 19.0, lower_bound: 19.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.000937544999999318}
rows: 6
cols: 7
obstacles: ['C1,1', 'C1,6', 'C2,5', 'C2,7', 'C3,1', 'C3,2', 'C4,4', 'C6,2', 'C6,3', 'C6,4']
goals: ['C1,5', 'C2,1', 'C2,2', 'C2,4', 'C4,1', 'C4,2', 'C4,6']
start: C2,6
