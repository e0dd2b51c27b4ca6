task: boxnet_v2
id: t7_17
tier: 7
seed: 2700018
reference: {answer: '[{"box1": "C2,1", "box2": "C2,6", "box3": "C2,5", "box4": "C1,2", "box5": "C1,6"},
    {"box1": "C1,1", "box2": "C2,5", "box3": "C1,5", "box4": "C2,2", "box5": "C1,5"}, {"box1": "C1,2",
    "box2": "C2,4", "box3": "C1,4", "box4": "C2,2", "box5": "C1,5"}, {"box1": "C1,3", "box2": "C2,3",
    "box3": "C1,3", "box4": "C2,2", "box5": "C1,4"}, {"box1": "C1,4", "box2": "C2,2", "box3": "C1,3",
    "box4": "C2,2", "box5": "C1,3"}, {"box1": "C1,4", "box2": "C2,1", "box3": "C1,2", "box4": "C2,2",
    "box5": "C1,3"}]', cost: 6.0, lower_bound: 6.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 2
cols: 6
initial: {box1: 'C2,1', box2: 'C2,6', box3: 'C2,5', box4: 'C1,2', box5: 'C1,6'}
goal: {box1: 'C1,4', box2: 'C2,1', box3: 'C1,2', box4: 'C2,2', box5: 'C1,3'}
