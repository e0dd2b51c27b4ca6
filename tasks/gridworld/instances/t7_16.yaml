task: gridworld
id: t7_16
tier: 7
seed: 5700019
reference: {answer: '["C2,3", "C2,2", "C3,2", "C4,2", "C3,2", "C3,1", "C2,1", "C2,2", "C2,3", "C2,4",
    "C3,4", "C3,5", "C4,5", "C4,6", "C5,6", "C4,6", "C3,6", "C2,6", "C2,7"]', cost: 18.0, lower_bound: 18.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0009609549999822775}
rows: 6
cols: 7
obstacles: ['C1,5', 'C3,3', 'C4,4', 'C5,3', 'C5,5', 'C5,7', 'C6,4', 'C6,5', 'C6,6', 'C6,7']
goals: ['C2,1', 'C2,7', 'C3,2', 'C3,5', 'C4,2', 'C4,5', 'C5,6']
start: C2,3
