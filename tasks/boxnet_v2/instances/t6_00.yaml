task: boxnet_v2
id: t6_00
tier: 6
seed: 2600001
reference: {answer: '[{"box1": "C1,5", "box2": "C2,3", "box3": "C2,4"}, {"box1": "C2,5", "box2": "C1,3",
    "box3": "C1,4"}, {"box1": "C2,4", "box2": "C1,2", "box3": "C1,3"}, {"box1": "C2,3", "box2": "C1,1",
    "box3": "C1,2"}]', cost: 4.0, lower_bound: 4.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0}
rows: 2
cols: 8
initial: {box1: 'C1,5', box2: 'C2,3', box3: 'C2,4'}
goal: {box1: 'C2,3', box2: 'C1,1', box3: 'C1,2'}
