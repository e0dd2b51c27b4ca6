task: boxnet_v2
id: t3_11
tier: 3
seed: 2300012
reference: {answer: '[{"box1": "C3,3", "box2": "C1,6", "box3": "C3,2", "box4": "C1,2", "box5": "C2,5"},
    {"box1": "C3,4", "box2": "C2,6", "box3": "C3,3", "box4": "C1,2", "box5": "C3,5"}, {"box1": "C3,5",
    "box2": "C2,6", "box3": "C3,4", "box4": "C1,2", "box5": "C3,4"}, {"box1": "C3,5", "box2": "C2,6",
    "box3": "C3,5", "box4": "C1,2", "box5": "C3,4"}, {"box1": "C3,5", "box2": "C2,6", "box3": "C3,6",
    "box4": "C1,2", "box5": "C3,3"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'max over boxes of Manhattan
    distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0002}
rows: 3
cols: 6
initial: {box1: 'C3,3', box2: 'C1,6', box3: 'C3,2', box4: 'C1,2', box5: 'C2,5'}
goal: {box1: 'C3,5', box2: 'C2,6', box3: 'C3,6', box4: 'C1,2', box5: 'C3,3'}
