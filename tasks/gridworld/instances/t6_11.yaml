task: gridworld
id: t6_11
tier: 6
seed: 5600017
reference: {answer: '["C1,1", "C2,1", "C3,1", "C3,2", "C4,2", "C5,2", "C6,2", "C6,3", "C5,3", "C4,3",
    "C4,4", "C4,5", "C5,5", "C4,5", "C4,6", "C3,6", "C2,6", "C2,5"]', cost: 17.0, lower_bound: 17.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0009136329999819282}
rows: 6
cols: 6
obstacles: ['C1,4', 'C1,5', 'C2,2', 'C2,4', 'C3,3', 'C3,4', 'C3,5', 'C4,1', 'C5,4', 'C5,6']
goals: ['C2,5', 'C4,3', 'C4,6', 'C5,3', 'C5,5', 'C6,2', 'C6,3']
start: C1,1
