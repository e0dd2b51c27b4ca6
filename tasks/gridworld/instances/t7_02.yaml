task: gridworld
id: t7_02
tier: 7
seed: 5700004
reference: {answer: '["C5,7", "C5,6", "C5,5", "C5,4", "C5,3", "C4,3", "C4,2", "C4,1", "C5,1", "C6,1",
    "C5,1", "C4,1", "C3,1", "C2,1", "C1,1", "C2,1", "C2,2", "C2,3", "C2,4", "C1,4"]', cost: 19.0, lower_bound: 19.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0009585330000163594}
rows: 6
cols: 7
obstacles: ['C1,3', 'C1,5', 'C3,3', 'C3,6', 'C3,7', 'C4,4', 'C6,3', 'C6,4', 'C6,5', 'C6,7']
goals: ['C1,1', 'C1,4', 'C4,3', 'C5,3', 'C5,5', 'C5,6', 'C6,1']
start: C5,7
