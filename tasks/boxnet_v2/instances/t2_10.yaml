task: boxnet_v2
id: t2_10
tier: 2
seed: 2200011
reference: {answer: '[{"box1": "C2,4", "box2": "C1,6", "box3": "C3,3", "box4": "C4,6", "box5": "C4,1",
    "box6": "C1,4"}, {"box1": "C3,4", "box2": "C1,6", "box3": "C4,3", "box4": "C3,6", "box5": "C3,1",
    "box6": "C2,4"}, {"box1": "C3,4", "box2": "C1,6", "box3": "C4,2", "box4": "C2,6", "box5": "C2,1",
    "box6": "C2,3"}, {"box1": "C3,4", "box2": "C1,6", "box3": "C4,2", "box4": "C2,5", "box5": "C2,2",
    "box6": "C2,2"}, {"box1": "C3,4", "box2": "C1,6", "box3": "C4,2", "box4": "C2,4", "box5": "C2,3",
    "box6": "C2,2"}, {"box1": "C3,4", "box2": "C1,6", "box3": "C4,2", "box4": "C2,3", "box5": "C2,4",
    "box6": "C2,1"}, {"box1": "C3,4", "box2": "C1,6", "box3": "C4,2", "box4": "C2,2", "box5": "C2,4",
    "box6": "C2,1"}]', cost: 7.0, lower_bound: 7.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 4
cols: 6
initial: {box1: 'C2,4', box2: 'C1,6', box3: 'C3,3', box4: 'C4,6', box5: 'C4,1', box6: 'C1,4'}
goal: {box1: 'C3,4', box2: 'C1,6', box3: 'C4,2', box4: 'C2,2', box5: 'C2,4', box6: 'C2,1'}
