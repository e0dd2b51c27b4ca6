task: gridworld
id: t1_09
tier: 1
seed: 5100013
reference: {answer: '["C3,4", "C3,3", "C4,3", "C3,3", "C2,3", "C2,4", "C2,3", "C1,3", "C1,2", "C1,1"]',
  cost: 9.0, lower_bound: 9.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.000244487999964349}
rows: 4
cols: 4
obstacles: ['C1,4', 'C2,1', 'C2,2', 'C4,1', 'C4,2']
goals: ['C1,1', 'C2,3', 'C2,4', 'C4,3']
start: C3,4
