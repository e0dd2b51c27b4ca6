task: boxnet_v2
id: t2_07
tier: 2
seed: 2200008
reference: {answer: '[{"box1": "C2,6", "box2": "C1,5", "box3": "C3,2", "box4": "C3,6", "box5": "C4,3"},
    {"box1": "C3,6", "box2": "C2,5", "box3": "C2,2", "box4": "C2,6", "box5": "C3,3"}, {"box1": "C3,6",
    "box2": "C3,5", "box3": "C2,3", "box4": "C2,6", "box5": "C2,3"}, {"box1": "C3,6", "box2": "C4,5",
    "box3": "C2,3", "box4": "C2,6", "box5": "C1,3"}, {"box1": "C3,6", "box2": "C4,4", "box3": "C2,3",
    "box4": "C2,6", "box5": "C1,2"}, {"box1": "C3,6", "box2": "C4,3", "box3": "C2,3", "box4": "C2,6",
    "box5": "C1,1"}, {"box1": "C3,6", "box2": "C4,2", "box3": "C2,3", "box4": "C2,6", "box5": "C1,1"},
    {"box1": "C3,6", "box2": "C4,1", "box3": "C2,3", "box4": "C2,6", "box5": "C1,1"}]', cost: 8.0, lower_bound: 8.0,
  bound_method: 'max over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true,
  solver: greedy+bound, seconds: 0.0042}
rows: 4
cols: 6
initial: {box1: 'C2,6', box2: 'C1,5', box3: 'C3,2', box4: 'C3,6', box5: 'C4,3'}
goal: {box1: 'C3,6', box2: 'C4,1', box3: 'C2,3', box4: 'C2,6', box5: 'C1,1'}
