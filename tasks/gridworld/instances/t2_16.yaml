task: gridworld
id: t2_16
tier: 2
seed: 5200021
reference: {answer: '["C3,1", "C4,1", "C4,2", "C4,3", "C4,4", "C4,5", "C3,5", "C2,5", "C2,4", "C1,4"]',
  cost: 9.0, lower_bound: 9.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.00022828599998092614}
rows: 4
cols: 5
obstacles: ['C1,2', 'C1,3', 'C2,1', 'C3,2', 'C3,3']
goals: ['C1,4', 'C2,5', 'C4,1', 'C4,5']
start: C3,1
