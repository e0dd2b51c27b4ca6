task: boxnet_v2
id: t7_15
tier: 7
seed: 2700016
reference: {answer: '[{"box1": "C1,1", "box2": "C2,4", "box3": "C2,3", "box4": "C1,5"}, {"box1": "C1,2",
    "box2": "C2,5", "box3": "C2,4", "box4": "C1,4"}, {"box1": "C1,2", "box2": "C1,5", "box3": "C2,5",
    "box4": "C1,3"}]', cost: 3.0, lower_bound: 3.0, bound_method: 'max over boxes of Manhattan distance,
    met by CP-SAT (states = steps + 1)', proven: true, solver: cpsat, seconds: 0.006}
rows: 2
cols: 6
initial: {box1: 'C1,1', box2: 'C2,4', box3: 'C2,3', box4: 'C1,5'}
goal: {box1: 'C1,2', box2: 'C1,5', box3: 'C2,5', box4: 'C1,3'}
