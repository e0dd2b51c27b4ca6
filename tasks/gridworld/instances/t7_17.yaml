task: gridworld
id: t7_17
tier: 7
seed: 5700020
reference: {answer: '["C6,4", "C6,5", "C6,6", "C6,7", "C6,6", "C6,5", "C6,4", "C6,3", "C6,2", "C5,2",
    "C5,1", "C4,1", "C3,1", "C2,1", "C2,2", "C2,3", "C2,4", "C1,4", "C2,4", "C2,5", "C2,6", "C2,7"]',
  cost: 21.0, lower_bound: 21.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.0009762579999801346}
rows: 6
cols: 7
obstacles: ['C1,3', 'C1,5', 'C1,7', 'C3,4', 'C3,5', 'C4,2', 'C4,7', 'C5,3', 'C5,4', 'C5,5']
goals: ['C1,4', 'C2,7', 'C3,1', 'C5,1', 'C5,2', 'C6,5', 'C6,7']
start: C6,4
