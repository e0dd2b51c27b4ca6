task: boxnet_v2
id: t5_18
tier: 5
seed: 2500019
reference: {answer: '[{"box1": "C2,1", "box2": "C1,3", "box3": "C4,5", "box4": "C3,4", "box5": "C5,3",
    "box6": "C5,2", "box7": "C4,4", "box8": "C1,2"}, {"box1": "C3,1", "box2": "C2,3", "box3": "C3,5",
    "box4": "C2,4", "box5": "C4,3", "box6": "C4,2", "box7": "C3,4", "box8": "C2,2"}, {"box1": "C4,1",
    "box2": "C2,3", "box3": "C3,4", "box4": "C2,5", "box5": "C3,3", "box6": "C4,2", "box7": "C2,4", "box8":
    "C3,2"}, {"box1": "C4,2", "box2": "C2,3", "box3": "C3,3", "box4": "C2,5", "box5": "C3,4", "box6":
    "C4,2", "box7": "C1,4", "box8": "C4,2"}, {"box1": "C4,3", "box2": "C2,3", "box3": "C3,2", "box4":
    "C2,5", "box5": "C3,4", "box6": "C4,2", "box7": "C1,3", "box8": "C4,2"}, {"box1": "C4,4", "box2":
    "C2,3", "box3": "C3,2", "box4": "C2,5", "box5": "C3,4", "box6": "C4,2", "box7": "C1,3", "box8": "C4,3"},
    {"box1": "C4,5", "box2": "C2,3", "box3": "C3,2", "box4": "C2,5", "box5": "C3,4", "box6": "C4,2", "box7":
    "C1,3", "box8": "C4,4"}]', cost: 7.0, lower_bound: 7.0, bound_method: 'max over boxes of Manhattan
    distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 5
cols: 5
initial: {box1: 'C2,1', box2: 'C1,3', box3: 'C4,5', box4: 'C3,4', box5: 'C5,3', box6: 'C5,2', box7: 'C4,4',
  box8: 'C1,2'}
goal: {box1: 'C4,5', box2: 'C2,3', box3: 'C3,2', box4: 'C2,5', box5: 'C3,4', box6: 'C4,2', box7: 'C1,3',
  box8: 'C4,4'}
