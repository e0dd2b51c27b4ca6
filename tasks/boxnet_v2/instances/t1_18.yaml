task: boxnet_v2
id: t1_18
tier: 1
seed: 2100019
reference: {answer: '[{"box1": "C2,4", "box2": "C3,8", "box3": "C4,6", "box4": "C2,5", "box5": "C2,6",
    "box6": "C3,5"}, {"box1": "C2,5", "box2": "C3,7", "box3": "C4,5", "box4": "C1,5", "box5": "C3,6",
    "box6": "C3,4"}, {"box1": "C3,5", "box2": "C3,6", "box3": "C4,4", "box4": "C1,4", "box5": "C3,7",
    "box6": "C2,4"}, {"box1": "C4,5", "box2": "C4,6", "box3": "C4,3", "box4": "C1,3", "box5": "C4,7",
    "box6": "C2,3"}, {"box1": "C3,5", "box2": "C4,5", "box3": "C3,3", "box4": "C1,2", "box5": "C4,8",
    "box6": "C2,3"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'max over boxes of Manhattan distance,
    met by CP-SAT (states = steps + 1)', proven: true, solver: cpsat, seconds: 0.0061}
rows: 4
cols: 8
initial: {box1: 'C2,4', box2: 'C3,8', box3: 'C4,6', box4: 'C2,5', box5: 'C2,6', box6: 'C3,5'}
goal: {box1: 'C3,5', box2: 'C4,5', box3: 'C3,3', box4: 'C1,2', box5: 'C4,8', box6: 'C2,3'}
