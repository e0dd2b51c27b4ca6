task: boxnet_v2
id: t1_10
tier: 1
seed: 2100011
reference: {answer: '[{"box1": "C2,6", "box2": "C3,7", "box3": "C1,3", "box4": "C4,4"}, {"box1": "C3,6",
    "box2": "C2,7", "box3": "C2,3", "box4": "C3,4"}, {"box1": "C3,7", "box2": "C1,7", "box3": "C3,3",
    "box4": "C2,4"}, {"box1": "C3,7", "box2": "C1,8", "box3": "C4,3", "box4": "C1,4"}]', cost: 4.0, lower_bound: 4.0,
  bound_method: 'max over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true,
  solver: greedy+bound, seconds: 0.0001}
rows: 4
cols: 8
initial: {box1: 'C2,6', box2: 'C3,7', box3: 'C1,3', box4: 'C4,4'}
goal: {box1: 'C3,7', box2: 'C1,8', box3: 'C4,3', box4: 'C1,4'}
