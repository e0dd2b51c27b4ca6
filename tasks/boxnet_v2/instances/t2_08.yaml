task: boxnet_v2
id: t2_08
tier: 2
seed: 2200009
reference: {answer: '[{"box1": "C1,5", "box2": "C2,1", "box3": "C1,4", "box4": "C4,1"}, {"box1": "C1,6",
    "box2": "C1,1", "box3": "C1,3", "box4": "C3,1"}, {"box1": "C1,6", "box2": "C1,2", "box3": "C1,2",
    "box4": "C2,1"}, {"box1": "C1,6", "box2": "C1,3", "box3": "C1,2", "box4": "C2,1"}, {"box1": "C1,6",
    "box2": "C1,4", "box3": "C1,2", "box4": "C2,1"}, {"box1": "C1,6", "box2": "C1,5", "box3": "C1,2",
    "box4": "C2,1"}]', cost: 6.0, lower_bound: 6.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 4
cols: 6
initial: {box1: 'C1,5', box2: 'C2,1', box3: 'C1,4', box4: 'C4,1'}
goal: {box1: 'C1,6', box2: 'C1,5', box3: 'C1,2', box4: 'C2,1'}
