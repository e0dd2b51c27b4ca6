task: gridworld
id: t1_00
tier: 1
seed: 5100001
reference: {answer: '["C2,4", "C1,4", "C2,4", "C3,4", "C3,3", "C3,2", "C3,1", "C2,1", "C2,2"]', cost: 8.0,
  lower_bound: 8.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp, open path)',
  proven: true, solver: bfs+held-karp, seconds: 0.0011000629999671219}
rows: 4
cols: 4
obstacles: ['C1,1', 'C1,3', 'C2,3', 'C4,1', 'C4,2']
goals: ['C1,4', 'C2,2', 'C3,1', 'C3,3']
start: C2,4
