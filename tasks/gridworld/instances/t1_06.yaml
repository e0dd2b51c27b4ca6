task: gridworld
id: t1_06
tier: 1
seed: 5100009
reference: {answer: '["C3,3", "C3,2", "C4,2", "C3,2", "C2,2", "C2,3", "C2,4"]', cost: 6.0, lower_bound: 6.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.000301165999985642}
rows: 4
cols: 4
obstacles: ['C1,2', 'C2,1', 'C3,1', 'C3,4', 'C4,4']
goals: ['C2,2', 'C2,3', 'C2,4', 'C4,2']
start: C3,3
