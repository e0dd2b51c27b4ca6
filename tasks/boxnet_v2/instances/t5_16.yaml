task: boxnet_v2
id: t5_16
tier: 5
seed: 2500017
reference: {answer: '[{"box1": "C4,3", "box2": "C5,3", "box3": "C2,1", "box4": "C3,5", "box5": "C2,3",
    "box6": "C5,4"}, {"box1": "C4,2", "box2": "C4,3", "box3": "C3,1", "box4": "C4,5", "box5": "C3,3",
    "box6": "C4,4"}, {"box1": "C4,2", "box2": "C3,3", "box3": "C3,2", "box4": "C5,5", "box5": "C4,3",
    "box6": "C3,4"}, {"box1": "C4,2", "box2": "C2,3", "box3": "C3,2", "box4": "C5,4", "box5": "C4,4",
    "box6": "C2,4"}, {"box1": "C4,2", "box2": "C2,4", "box3": "C3,2", "box4": "C5,3", "box5": "C4,4",
    "box6": "C1,4"}, {"box1": "C4,2", "box2": "C2,4", "box3": "C3,2", "box4": "C5,3", "box5": "C4,4",
    "box6": "C1,5"}]', cost: 6.0, lower_bound: 6.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 5
cols: 5
initial: {box1: 'C4,3', box2: 'C5,3', box3: 'C2,1', box4: 'C3,5', box5: 'C2,3', box6: 'C5,4'}
goal: {box1: 'C4,2', box2: 'C2,4', box3: 'C3,2', box4: 'C5,3', box5: 'C4,4', box6: 'C1,5'}
