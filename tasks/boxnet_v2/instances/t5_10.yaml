task: boxnet_v2
id: t5_10
tier: 5
seed: 2500011
reference: {answer: '[{"box1": "C3,2", "box2": "C3,5", "box3": "C2,1", "box4": "C1,4"}, {"box1": "C4,2",
    "box2": "C4,5", "box3": "C3,1", "box4": "C2,4"}, {"box1": "C4,1", "box2": "C5,5", "box3": "C4,1",
    "box4": "C2,5"}, {"box1": "C4,1", "box2": "C5,4", "box3": "C5,1", "box4": "C2,5"}, {"box1": "C4,1",
    "box2": "C5,3", "box3": "C5,2", "box4": "C2,5"}, {"box1": "C4,1", "box2": "C5,2", "box3": "C5,3",
    "box4": "C2,5"}, {"box1": "C4,1", "box2": "C5,1", "box3": "C5,4", "box4": "C2,5"}]', cost: 7.0, lower_bound: 7.0,
  bound_method: 'max over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true,
  solver: greedy+bound, seconds: 0.0001}
rows: 5
cols: 5
initial: {box1: 'C3,2', box2: 'C3,5', box3: 'C2,1', box4: 'C1,4'}
goal: {box1: 'C4,1', box2: 'C5,1', box3: 'C5,4', box4: 'C2,5'}
