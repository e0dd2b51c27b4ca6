task: gridworld
id: t7_10
tier: 7
seed: 5700012
reference: {answer: '["C5,5", "C4,5", "C4,6", "C4,7", "C3,7", "C4,7", "C4,6", "C5,6", "C6,6", "C6,5",
    "C6,4", "C6,3", "C5,3", "C5,2", "C5,1", "C4,1", "C4,2", "C4,3", "C4,4", "C3,4", "C2,4", "C2,3", "C1,3",
    "C1,4"]', cost: 23.0, lower_bound: 23.0, bound_method: 'exact: BFS distances + subset DP over goals
    (Held-Karp, open path)', proven: true, solver: bfs+held-karp, seconds: 0.0009979429999589229}
rows: 6
cols: 7
obstacles: ['C1,7', 'C2,2', 'C2,5', 'C2,6', 'C2,7', 'C3,1', 'C3,3', 'C3,6', 'C5,4', 'C6,2']
goals: ['C1,4', 'C2,3', 'C3,7', 'C4,4', 'C5,1', 'C6,3', 'C6,6']
start: C5,5
