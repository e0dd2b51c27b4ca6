task: gridworld
id: t4_02
tier: 4
seed: 5400011
reference: {answer: '["C4,2", "C4,1", "C3,1", "C3,2", "C3,3", "C3,4", "C4,4", "C3,4", "C2,4", "C1,4",
    "C1,5"]', cost: 10.0, lower_bound: 10.0, bound_method: 'exact: BFS distances + subset DP over goals
    (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0004671610000173132}
rows: 5
cols: 5
obstacles: ['C1,2', 'C1,3', 'C2,1', 'C2,2', 'C2,5', 'C3,5', 'C5,2', 'C5,5']
goals: ['C1,5', 'C3,1', 'C3,2', 'C3,3', 'C4,1', 'C4,4']
start: C4,2
