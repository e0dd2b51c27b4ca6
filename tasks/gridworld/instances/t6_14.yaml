task: gridworld
id: t6_14
tier: 6
seed: 5600022
reference: {answer: '["C6,4", "C5,4", "C5,3", "C5,2", "C6,2", "C6,1", "C5,1", "C5,2", "C5,3", "C4,3",
    "C3,3", "C2,3", "C2,4", "C3,4", "C3,5", "C3,6", "C2,6", "C1,6"]', cost: 17.0, lower_bound: 17.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0009408790000406952}
rows: 6
cols: 6
obstacles: ['C1,3', 'C1,5', 'C2,5', 'C3,1', 'C4,1', 'C4,6', 'C5,6', 'C6,3', 'C6,5', 'C6,6']
goals: ['C1,6', 'C2,4', 'C3,5', 'C4,3', 'C5,3', 'C6,1', 'C6,2']
start: C6,4
