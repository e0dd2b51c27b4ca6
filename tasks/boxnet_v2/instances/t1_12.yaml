task: boxnet_v2
id: t1_12
tier: 1
seed: 2100013
reference: {answer: '[{"box1": "C1,7", "box2": "C3,7", "box3": "C4,5", "box4": "C4,1", "box5": "C3,6",
    "box6": "C2,8"}, {"box1": "C2,7", "box2": "C3,6", "box3": "C3,5", "box4": "C3,1", "box5": "C3,7",
    "box6": "C1,8"}, {"box1": "C3,7", "box2": "C3,5", "box3": "C2,5", "box4": "C2,1", "box5": "C3,8",
    "box6": "C1,7"}, {"box1": "C4,7", "box2": "C3,4", "box3": "C1,5", "box4": "C2,1", "box5": "C3,8",
    "box6": "C1,6"}, {"box1": "C4,6", "box2": "C3,3", "box3": "C1,4", "box4": "C2,1", "box5": "C3,8",
    "box6": "C1,5"}, {"box1": "C4,5", "box2": "C3,2", "box3": "C1,3", "box4": "C2,1", "box5": "C3,8",
    "box6": "C1,4"}, {"box1": "C4,4", "box2": "C3,1", "box3": "C1,3", "box4": "C2,1", "box5": "C3,8",
    "box6": "C1,3"}, {"box1": "C4,3", "box2": "C3,1", "box3": "C1,3", "box4": "C2,1", "box5": "C3,8",
    "box6": "C1,2"}]', cost: 8.0, lower_bound: 8.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0002}
rows: 4
cols: 8
initial: {box1: 'C1,7', box2: 'C3,7', box3: 'C4,5', box4: 'C4,1', box5: 'C3,6', box6: 'C2,8'}
goal: {box1: 'C4,3', box2: 'C3,1', box3: 'C1,3', box4: 'C2,1', box5: 'C3,8', box6: 'C1,2'}
