task: boxnet_v2
id: t2_16
tier: 2
seed: 2200017
reference: {answer: '[{"box1": "C1,4", "box2": "C3,2", "box3": "C4,5", "box4": "C3,6", "box5": "C2,5",
    "box6": "C3,4"}, {"box1": "C1,3", "box2": "C4,2", "box3": "C4,4", "box4": "C3,5", "box5": "C1,5",
    "box6": "C4,4"}, {"box1": "C1,3", "box2": "C4,2", "box3": "C4,4", "box4": "C3,4", "box5": "C1,4",
    "box6": "C4,3"}, {"box1": "C1,3", "box2": "C4,2", "box3": "C4,3", "box4": "C3,3", "box5": "C1,4",
    "box6": "C4,2"}, {"box1": "C1,3", "box2": "C4,2", "box3": "C4,3", "box4": "C3,2", "box5": "C1,4",
    "box6": "C4,1"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 4
cols: 6
initial: {box1: 'C1,4', box2: 'C3,2', box3: 'C4,5', box4: 'C3,6', box5: 'C2,5', box6: 'C3,4'}
goal: {box1: 'C1,3', box2: 'C4,2', box3: 'C4,3', box4: 'C3,2', box5: 'C1,4', box6: 'C4,1'}
