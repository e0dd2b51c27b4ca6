task: gridworld
id: t7_15
tier: 7
seed: 5700018
reference: {answer: '["C6,3", "C6,4", "C6,5", "C5,5", "C5,6", "C5,7", "C6,7", "C5,7", "C4,7", "C3,7",
    "C2,7", "C1,7", "C1,6", "C1,5", "C1,4", "C1,3", "C2,3", "C3,3"]', cost: 17.0, lower_bound: 17.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0010190999999508676}
rows: 6
cols: 7
obstacles: ['C1,2', 'C2,5', 'C3,1', 'C3,6', 'C4,3', 'C5,3', 'C5,4', 'C6,1', 'C6,2', 'C6,6']
goals: ['C1,3', 'C1,6', 'C2,3', 'C3,3', 'C5,5', 'C5,7', 'C6,7']
start: C6,3
