task: gridworld
id: t2_07
tier: 2
seed: 5200009
reference: {answer: '["C3,5", "C3,4", "C3,3", "C4,3", "C3,3", "C3,4", "C2,4", "C2,3", "C2,2", "C2,1"]',
  cost: 9.0, lower_bound: 9.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.00020920399998658468}
rows: 4
cols: 5
obstacles: ['C1,4', 'C1,5', 'C2,5', 'C4,4', 'C4,5']
goals: ['C2,1', 'C2,4', 'C3,4', 'C4,3']
start: C3,5
