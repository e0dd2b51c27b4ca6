task: gridworld
id: t3_08
tier: 3
seed: 5300011
reference: {answer: '["C4,3", "C4,4", "C5,4", "C4,4", "C3,4", "C3,5", "C3,4", "C3,3", "C3,2", "C2,2",
    "C1,2"]', cost: 10.0, lower_bound: 10.0, bound_method: 'exact: BFS distances + subset DP over goals
    (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.00026482799995619644}
rows: 5
cols: 5
obstacles: ['C1,4', 'C2,3', 'C3,1', 'C4,1', 'C4,2']
goals: ['C1,2', 'C2,2', 'C3,5', 'C5,4']
start: C4,3
