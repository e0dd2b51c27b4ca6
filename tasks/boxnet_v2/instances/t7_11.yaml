task: boxnet_v2
id: t7_11
tier: 7
seed: 2700012
reference: {answer: '[{"box1": "C2,5", "box2": "C1,6", "box3": "C1,2"}, {"box1": "C2,4", "box2": "C1,6",
    "box3": "C1,3"}, {"box1": "C2,3", "box2": "C1,5", "box3": "C1,4"}, {"box1": "C2,2", "box2": "C1,4",
    "box3": "C2,4"}]', cost: 4.0, lower_bound: 4.0, bound_method: 'max over boxes of Manhattan distance,
    met by CP-SAT (states = steps + 1)', proven: true, solver: cpsat, seconds: 0.0021}
rows: 2
cols: 6
initial: {box1: 'C2,5', box2: 'C1,6', box3: 'C1,2'}
goal: {box1: 'C2,2', box2: 'C1,4', box3: 'C2,4'}
