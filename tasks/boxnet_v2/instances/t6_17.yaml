task: boxnet_v2
id: t6_17
tier: 6
seed: 2600018
reference: {answer: '[{"box1": "C1,1", "box2": "C1,7", "box3": "C2,8", "box4": "C1,5", "box5": "C1,8"},
    {"box1": "C2,1", "box2": "C1,6", "box3": "C1,8", "box4": "C2,5", "box5": "C1,7"}, {"box1": "C2,1",
    "box2": "C1,6", "box3": "C1,8", "box4": "C2,4", "box5": "C1,6"}, {"box1": "C2,1", "box2": "C1,6",
    "box3": "C1,8", "box4": "C2,4", "box5": "C1,5"}, {"box1": "C2,1", "box2": "C1,6", "box3": "C1,8",
    "box4": "C2,4", "box5": "C1,4"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'max over boxes of Manhattan
    distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 2
cols: 8
initial: {box1: 'C1,1', box2: 'C1,7', box3: 'C2,8', box4: 'C1,5', box5: 'C1,8'}
goal: {box1: 'C2,1', box2: 'C1,6', box3: 'C1,8', box4: 'C2,4', box5: 'C1,4'}
