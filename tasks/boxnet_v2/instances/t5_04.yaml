task: boxnet_v2
id: t5_04
tier: 5
seed: 2500005
reference: {answer: '[{"box1": "C1,3", "box2": "C5,5", "box3": "C1,4", "box4": "C3,2", "box5": "C4,2",
    "box6": "C2,5"}, {"box1": "C2,3", "box2": "C4,5", "box3": "C2,4", "box4": "C3,2", "box5": "C3,2",
    "box6": "C1,5"}, {"box1": "C3,3", "box2": "C3,5", "box3": "C2,3", "box4": "C3,2", "box5": "C2,2",
    "box6": "C1,4"}, {"box1": "C3,4", "box2": "C3,5", "box3": "C2,2", "box4": "C3,2", "box5": "C1,2",
    "box6": "C1,3"}, {"box1": "C3,4", "box2": "C3,5", "box3": "C2,1", "box4": "C3,2", "box5": "C1,3",
    "box6": "C1,2"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'max over boxes of Manhattan distance,
    met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 5
cols: 5
initial: {box1: 'C1,3', box2: 'C5,5', box3: 'C1,4', box4: 'C3,2', box5: 'C4,2', box6: 'C2,5'}
goal: {box1: 'C3,4', box2: 'C3,5', box3: 'C2,1', box4: 'C3,2', box5: 'C1,3', box6: 'C1,2'}
