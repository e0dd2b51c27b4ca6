task: boxnet_v2
id: t1_05
tier: 1
seed: 2100006
reference: {answer: '[{"box1": "C3,3", "box2": "C2,2", "box3": "C3,6", "box4": "C3,4"}, {"box1": "C3,2",
    "box2": "C2,3", "box3": "C4,6", "box4": "C3,5"}, {"box1": "C3,1", "box2": "C2,4", "box3": "C4,6",
    "box4": "C3,5"}, {"box1": "C3,1", "box2": "C2,5", "box3": "C4,6", "box4": "C3,5"}]', cost: 4.0, lower_bound: 4.0,
  bound_method: 'max over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true,
  solver: greedy+bound, seconds: 0.0001}
rows: 4
cols: 8
initial: {box1: 'C3,3', box2: 'C2,2', box3: 'C3,6', box4: 'C3,4'}
goal: {box1: 'C3,1', box2: 'C2,5', box3: 'C4,6', box4: 'C3,5'}
