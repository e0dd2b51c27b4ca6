task: boxnet_v2
id: t4_03
tier: 4
seed: 2400004
reference: {answer: '[{"box1": "C1,1", "box2": "C1,5", "box3": "C1,7", "box4": "C2,5"}, {"box1": "C2,1",
    "box2": "C1,6", "box3": "C1,6", "box4": "C2,5"}, {"box1": "C2,1", "box2": "C1,6", "box3": "C1,5",
    "box4": "C2,5"}, {"box1": "C2,1", "box2": "C1,7", "box3": "C1,4", "box4": "C2,5"}]', cost: 4.0, lower_bound: 4.0,
  bound_method: 'max over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true,
  solver: greedy+bound, seconds: 0.0001}
rows: 2
cols: 8
initial: {box1: 'C1,1', box2: 'C1,5', box3: 'C1,7', box4: 'C2,5'}
goal: {box1: 'C2,1', box2: 'C1,7', box3: 'C1,4', box4: 'C2,5'}
