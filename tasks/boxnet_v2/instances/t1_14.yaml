task: boxnet_v2
id: t1_14
tier: 1
seed: 2100015
reference: {answer: '[{"box1": "C4,2", "box2": "C1,7", "box3": "C1,1", "box4": "C3,7", "box5": "C2,1",
    "box6": "C4,1"}, {"box1": "C4,3", "box2": "C2,7", "box3": "C2,1", "box4": "C2,7", "box5": "C2,2",
    "box6": "C4,2"}, {"box1": "C4,4", "box2": "C2,6", "box3": "C3,1", "box4": "C2,7", "box5": "C2,3",
    "box6": "C4,3"}, {"box1": "C4,4", "box2": "C2,5", "box3": "C3,1", "box4": "C2,6", "box5": "C2,4",
    "box6": "C4,4"}, {"box1": "C4,4", "box2": "C2,4", "box3": "C3,1", "box4": "C2,6", "box5": "C2,5",
    "box6": "C4,5"}, {"box1": "C4,4", "box2": "C2,3", "box3": "C3,1", "box4": "C2,6", "box5": "C2,5",
    "box6": "C4,6"}, {"box1": "C4,4", "box2": "C2,2", "box3": "C3,1", "box4": "C2,6", "box5": "C2,5",
    "box6": "C4,6"}]', cost: 7.0, lower_bound: 7.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 4
cols: 8
initial: {box1: 'C4,2', box2: 'C1,7', box3: 'C1,1', box4: 'C3,7', box5: 'C2,1', box6: 'C4,1'}
goal: {box1: 'C4,4', box2: 'C2,2', box3: 'C3,1', box4: 'C2,6', box5: 'C2,5', box6: 'C4,6'}
