task: boxnet_v2
id: t1_08
tier: 1
seed: 2100009
reference: {answer: '[{"box1": "C2,5", "box2": "C2,8", "box3": "C4,8", "box4": "C4,2", "box5": "C4,7",
    "box6": "C3,4"}, {"box1": "C1,5", "box2": "C3,8", "box3": "C3,8", "box4": "C3,2", "box5": "C4,6",
    "box6": "C2,4"}, {"box1": "C1,4", "box2": "C4,8", "box3": "C3,8", "box4": "C2,2", "box5": "C4,5",
    "box6": "C1,4"}, {"box1": "C1,4", "box2": "C4,7", "box3": "C3,7", "box4": "C2,3", "box5": "C4,5",
    "box6": "C1,5"}, {"box1": "C1,4", "box2": "C4,6", "box3": "C3,6", "box4": "C2,3", "box5": "C4,5",
    "box6": "C1,6"}, {"box1": "C1,4", "box2": "C4,6", "box3": "C3,6", "box4": "C2,3", "box5": "C4,5",
    "box6": "C1,7"}]', cost: 6.0, lower_bound: 6.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0109}
rows: 4
cols: 8
initial: {box1: 'C2,5', box2: 'C2,8', box3: 'C4,8', box4: 'C4,2', box5: 'C4,7', box6: 'C3,4'}
goal: {box1: 'C1,4', box2: 'C4,6', box3: 'C3,6', box4: 'C2,3', box5: 'C4,5', box6: 'C1,7'}
