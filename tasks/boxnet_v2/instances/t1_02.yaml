task: boxnet_v2
id: t1_02
tier: 1
seed: 2100003
reference: {answer: '[{"box1": "C2,5", "box2": "C4,7", "box3": "C1,6", "box4": "C3,5", "box5": "C4,4"},
    {"box1": "C2,6", "box2": "C3,7", "box3": "C2,6", "box4": "C3,6", "box5": "C3,4"}, {"box1": "C2,6",
    "box2": "C2,7", "box3": "C2,5", "box4": "C3,7", "box5": "C2,4"}, {"box1": "C2,6", "box2": "C2,8",
    "box3": "C2,4", "box4": "C3,8", "box5": "C1,4"}, {"box1": "C2,6", "box2": "C2,8", "box3": "C2,3",
    "box4": "C3,8", "box5": "C1,4"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'max over boxes of Manhattan
    distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 4
cols: 8
initial: {box1: 'C2,5', box2: 'C4,7', box3: 'C1,6', box4: 'C3,5', box5: 'C4,4'}
goal: {box1: 'C2,6', box2: 'C2,8', box3: 'C2,3', box4: 'C3,8', box5: 'C1,4'}
