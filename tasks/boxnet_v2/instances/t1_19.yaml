task: boxnet_v2
id: t1_19
tier: 1
seed: 2100020
reference: {answer: '[{"box1": "C3,6", "box2": "C2,1", "box3": "C3,8", "box4": "C4,1"}, {"box1": "C4,6",
    "box2": "C2,2", "box3": "C4,8", "box4": "C3,1"}, {"box1": "C4,5", "box2": "C2,2", "box3": "C4,7",
    "box4": "C3,2"}, {"box1": "C4,4", "box2": "C2,2", "box3": "C4,6", "box4": "C3,3"}, {"box1": "C4,3",
    "box2": "C2,2", "box3": "C4,5", "box4": "C3,4"}, {"box1": "C4,2", "box2": "C2,2", "box3": "C4,4",
    "box4": "C3,5"}, {"box1": "C4,2", "box2": "C2,2", "box3": "C4,3", "box4": "C3,6"}]', cost: 7.0, lower_bound: 7.0,
  bound_method: 'max over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true,
  solver: greedy+bound, seconds: 0.0001}
rows: 4
cols: 8
initial: {box1: 'C3,6', box2: 'C2,1', box3: 'C3,8', box4: 'C4,1'}
goal: {box1: 'C4,2', box2: 'C2,2', box3: 'C4,3', box4: 'C3,6'}
