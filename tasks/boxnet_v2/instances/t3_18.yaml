task: boxnet_v2
id: t3_18
tier: 3
seed: 2300019
reference: {answer: '[{"box1": "C1,3", "box2": "C2,5", "box3": "C1,4", "box4": "C1,5", "box5": "C2,3"},
    {"box1": "C2,3", "box2": "C3,5", "box3": "C2,4", "box4": "C2,5", "box5": "C3,3"}, {"box1": "C3,3",
    "box2": "C3,4", "box3": "C2,3", "box4": "C2,6", "box5": "C3,2"}, {"box1": "C3,4", "box2": "C3,3",
    "box3": "C2,3", "box4": "C2,6", "box5": "C3,1"}]', cost: 4.0, lower_bound: 4.0, bound_method: 'max
    over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound,
  seconds: 0.0001}
rows: 3
cols: 6
initial: {box1: 'C1,3', box2: 'C2,5', box3: 'C1,4', box4: 'C1,5', box5: 'C2,3'}
goal: {box1: 'C3,4', box2: 'C3,3', box3: 'C2,3', box4: 'C2,6', box5: 'C3,1'}
