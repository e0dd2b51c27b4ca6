task: boxnet_v2
id: t1_04
tier: 1
seed: 2100005
reference: {answer: '[{"box1": "C3,4", "box2": "C1,6", "box3": "C1,2", "box4": "C3,8", "box5": "C1,3"},
    {"box1": "C3,5", "box2": "C2,6", "box3": "C1,3", "box4": "C3,7", "box5": "C2,3"}, {"box1": "C3,6",
    "box2": "C3,6", "box3": "C1,4", "box4": "C3,6", "box5": "C3,3"}, {"box1": "C3,6", "box2": "C3,6",
    "box3": "C1,5", "box4": "C3,5", "box5": "C4,3"}, {"box1": "C3,7", "box2": "C3,6", "box3": "C1,6",
    "box4": "C3,4", "box5": "C4,4"}, {"box1": "C3,7", "box2": "C3,5", "box3": "C1,6", "box4": "C3,3",
    "box5": "C4,5"}, {"box1": "C3,7", "box2": "C3,5", "box3": "C1,6", "box4": "C3,2", "box5": "C4,6"},
    {"box1": "C3,7", "box2": "C3,5", "box3": "C1,6", "box4": "C3,1", "box5": "C4,7"}, {"box1": "C3,7",
    "box2": "C3,5", "box3": "C1,6", "box4": "C3,1", "box5": "C4,8"}]', cost: 9.0, lower_bound: 9.0, bound_method: 'max
    over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound,
  seconds: 0.0001}
rows: 4
cols: 8
initial: {box1: 'C3,4', box2: 'C1,6', box3: 'C1,2', box4: 'C3,8', box5: 'C1,3'}
goal: {box1: 'C3,7', box2: 'C3,5', box3: 'C1,6', box4: 'C3,1', box5: 'C4,8'}
