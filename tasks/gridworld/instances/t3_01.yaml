task: gridworld
id: t3_01
tier: 3
seed: 5300002
reference: {answer: '["C2,2", "C3,2", "C3,3", "C2,3", "C3,3", "C3,4", "C4,4", "C5,4"]', cost: 7.0, lower_bound: 7.0,
  bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)', proven: true, solver: bfs+held-karp,
  seconds: 0.0002463460000399209}
rows: 5
cols: 5
obstacles: ['C1,3', 'C1,5', 'C3,1', 'C4,3', 'C4,5']
goals: ['C2,3', 'C3,2', 'C3,3', 'C5,4']
start: C2,2
