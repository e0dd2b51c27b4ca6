task: gridworld
id: t7_00
tier: 7
seed: 5700001
reference: {answer: '["C2,6", "C3,6", "C4,6", "C5,6", "C5,5", "C6,5", "C5,5", "C5,6", "C4,6", "C3,6",
    "C3,5", "C2,5", "C2,4", "C2,3", "C2,2", "C2,1", "C1,1"]', cost: 16.0, lower_bound: 16.0, bound_method: 'exact:
    BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.001088965000008102}
rows: 6
cols: 7
obstacles: ['C1,7', 'C2,7', 'C3,2', 'C4,3', 'C4,5', 'C5,1', 'C5,3', 'C5,4', 'C6,1', 'C6,4']
goals: ['C1,1', 'C2,1', 'C2,5', 'C3,5', 'C3,6', 'C5,6', 'C6,5']
start: C2,6
