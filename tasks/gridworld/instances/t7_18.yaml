task: gridworld
id: t7_18
tier: 7
seed: 5700021
reference: {answer: '["C5,2", "C5,3", "C5,4", "C6,4", "C5,4", "C4,4", "C4,5", "C4,4", "C4,3", "C4,2",
    "C3,2", "C3,1", "C2,1", "C3,1", "C3,2", "C3,3", "C2,3", "C2,4", "C2,5", "C2,6", "C3,6", "C3,7"]',
  cost: 21.0, lower_bound: 21.0, bound_method: 'exact: BFS distances + subset DP over goals (Held-Karp,
    open path)', proven: true, solver: bfs+held-karp, seconds: 0.0013316530000224702}
rows: 6
cols: 7
obstacles: ['C1,1', 'C1,4', 'C1,7', 'C2,2', 'C3,5', 'C4,1', 'C4,6', 'C4,7', 'C5,6', 'C6,2']
goals: ['C2,1', 'C2,5', 'C3,6', 'C3,7', 'C4,5', 'C5,3', 'C6,4']
start: C5,2
