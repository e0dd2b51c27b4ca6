task: boxnet_v2
id: t5_15
tier: 5
seed: 2500016
reference: {answer: '[{"box1": "C5,4", "box2": "C5,2", "box3": "C1,1", "box4": "C1,2"}, {"box1": "C4,4",
    "box2": "C4,2", "box3": "C1,2", "box4": "C2,2"}, {"box1": "C4,3", "box2": "C3,2", "box3": "C1,3",
    "box4": "C3,2"}, {"box1": "C4,2", "box2": "C2,2", "box3": "C1,4", "box4": "C3,2"}, {"box1": "C4,2",
    "box2": "C2,3", "box3": "C1,4", "box4": "C3,1"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'max
    over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound,
  seconds: 0.0001}
rows: 5
cols: 5
initial: {box1: 'C5,4', box2: 'C5,2', box3: 'C1,1', box4: 'C1,2'}
goal: {box1: 'C4,2', box2: 'C2,3', box3: 'C1,4', box4: 'C3,1'}
