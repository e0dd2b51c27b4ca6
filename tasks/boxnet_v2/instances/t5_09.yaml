task: boxnet_v2
id: t5_09
tier: 5
seed: 2500010
reference: {answer: '[{"box1": "C2,4", "box2": "C1,5", "box3": "C2,5", "box4": "C4,4", "box5": "C1,4",
    "box6": "C4,1", "box7": "C2,1"}, {"box1": "C1,4", "box2": "C2,5", "box3": "C3,5", "box4": "C3,4",
    "box5": "C1,5", "box6": "C4,2", "box7": "C1,1"}, {"box1": "C1,4", "box2": "C2,5", "box3": "C4,5",
    "box4": "C2,4", "box5": "C1,5", "box6": "C4,3", "box7": "C1,2"}, {"box1": "C1,4", "box2": "C2,5",
    "box3": "C4,4", "box4": "C2,3", "box5": "C1,5", "box6": "C4,4", "box7": "C1,2"}, {"box1": "C1,4",
    "box2": "C2,5", "box3": "C4,3", "box4": "C2,2", "box5": "C1,5", "box6": "C4,4", "box7": "C1,2"}, {"box1":
    "C1,4", "box2": "C2,5", "box3": "C4,3", "box4": "C2,1", "box5": "C1,5", "box6": "C4,4", "box7": "C1,2"}]',
  cost: 6.0, lower_bound: 6.0, bound_method: 'max over boxes of Manhattan distance, met by a greedy plan
    (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 5
cols: 5
initial: {box1: 'C2,4', box2: 'C1,5', box3: 'C2,5', box4: 'C4,4', box5: 'C1,4', box6: 'C4,1', box7: 'C2,1'}
goal: {box1: 'C1,4', box2: 'C2,5', box3: 'C4,3', box4: 'C2,1', box5: 'C1,5', box6: 'C4,4', box7: 'C1,2'}
