task: boxnet_v2
id: t4_09
tier: 4
seed: 2400010
reference: {answer: '[{"box1": "C1,5", "box2": "C1,3", "box3": "C1,4", "box4": "C2,5", "box5": "C1,6",
    "box6": "C1,2"}, {"box1": "C2,5", "box2": "C2,3", "box3": "C1,5", "box4": "C1,5", "box5": "C1,7",
    "box6": "C1,3"}, {"box1": "C2,4", "box2": "C2,4", "box3": "C1,5", "box4": "C1,6", "box5": "C1,7",
    "box6": "C1,4"}, {"box1": "C2,4", "box2": "C2,5", "box3": "C1,5", "box4": "C1,6", "box5": "C1,7",
    "box6": "C1,5"}, {"box1": "C2,3", "box2": "C2,6", "box3": "C1,5", "box4": "C1,6", "box5": "C1,7",
    "box6": "C1,6"}, {"box1": "C2,3", "box2": "C2,7", "box3": "C1,5", "box4": "C1,6", "box5": "C1,7",
    "box6": "C1,7"}, {"box1": "C2,3", "box2": "C2,8", "box3": "C1,5", "box4": "C1,6", "box5": "C1,7",
    "box6": "C1,8"}]', cost: 7.0, lower_bound: 7.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 2
cols: 8
initial: {box1: 'C1,5', box2: 'C1,3', box3: 'C1,4', box4: 'C2,5', box5: 'C1,6', box6: 'C1,2'}
goal: {box1: 'C2,3', box2: 'C2,8', box3: 'C1,5', box4: 'C1,6', box5: 'C1,7', box6: 'C1,8'}
