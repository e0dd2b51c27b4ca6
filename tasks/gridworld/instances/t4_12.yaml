task: gridworld
id: t4_12
tier: 4
seed: 5400029
reference: {answer: '["C5,3", "C4,3", "C4,2", "C4,1", "C3,1", "C2,1", "C2,2", "C2,3", "C2,4", "C1,4"]',
  cost: 9.0, lower_bound: 9.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.00046088300001656535}
rows: 5
cols: 5
obstacles: ['C1,3', 'C2,5', 'C3,2', 'C3,3', 'C3,4', 'C3,5', 'C5,2', 'C5,4']
goals: ['C1,4', 'C2,1', 'C2,2', 'C2,3', 'C3,1', 'C4,2']
start: C5,3
