task: gridworld
id: t6_05
tier: 6
seed: 5600010
reference: {answer: '["C3,1", "C2,1", "C2,2", "C2,3", "C1,3", "C1,4", "C1,5", "C2,5", "C3,5", "C3,6",
    "C4,6", "C5,6", "C6,6", "C6,5", "C6,6", "C5,6", "C4,6", "C4,5", "C4,4", "C5,4", "C5,3", "C5,2", "C6,2"]',
  cost: 22.0, lower_bound: 22.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.0009343799999896873}
rows: 6
cols: 6
obstacles: ['C1,1', 'C1,2', 'C1,6', 'C2,4', 'C3,2', 'C3,3', 'C4,2', 'C5,1', 'C5,5', 'C6,4']
goals: ['C4,6', 'C5,2', 'C5,3', 'C5,4', 'C6,2', 'C6,5', 'C6,6']
start: C3,1
