task: boxnet_v2
id: t7_12
tier: 7
seed: 2700013
reference: {answer: '[{"box1": "C2,5", "box2": "C2,4", "box3": "C2,1", "box4": "C1,4"}, {"box1": "C2,5",
    "box2": "C1,4", "box3": "C2,2", "box4": "C1,3"}, {"box1": "C2,5", "box2": "C1,5", "box3": "C2,3",
    "box4": "C1,2"}, {"box1": "C2,5", "box2": "C1,6", "box3": "C2,3", "box4": "C1,1"}]', cost: 4.0, lower_bound: 4.0,
  bound_method: 'max over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true,
  solver: greedy+bound, seconds: 0.0001}
rows: 2
cols: 6
initial: {box1: 'C2,5', box2: 'C2,4', box3: 'C2,1', box4: 'C1,4'}
goal: {box1: 'C2,5', box2: 'C1,6', box3: 'C2,3', box4: 'C1,1'}
