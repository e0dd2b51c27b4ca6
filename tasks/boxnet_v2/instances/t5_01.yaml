task: boxnet_v2
id: t5_01
tier: 5
seed: 2500002
reference: {answer: '[{"box1": "C4,3", "box2": "C3,1", "box3": "C5,2", "box4": "C1,5", "box5": "C4,5",
    "box6": "C1,4", "box7": "C2,3", "box8": "C2,5"}, {"box1": "C3,3", "box2": "C4,1", "box3": "C4,2",
    "box4": "C1,5", "box5": "C4,4", "box6": "C2,4", "box7": "C2,2", "box8": "C3,5"}, {"box1": "C2,3",
    "box2": "C5,1", "box3": "C4,3", "box4": "C1,5", "box5": "C4,3", "box6": "C3,4", "box7": "C2,2", "box8":
    "C4,5"}, {"box1": "C2,4", "box2": "C5,2", "box3": "C4,4", "box4": "C1,5", "box5": "C4,3", "box6":
    "C4,4", "box7": "C2,2", "box8": "C5,5"}, {"box1": "C2,5", "box2": "C5,3", "box3": "C4,4", "box4":
    "C1,5", "box5": "C4,3", "box6": "C4,3", "box7": "C2,2", "box8": "C5,4"}, {"box1": "C2,5", "box2":
    "C5,4", "box3": "C4,4", "box4": "C1,5", "box5": "C4,3", "box6": "C4,2", "box7": "C2,2", "box8": "C5,4"},
    {"box1": "C2,5", "box2": "C5,5", "box3": "C4,4", "box4": "C1,5", "box5": "C4,3", "box6": "C4,2", "box7":
    "C2,2", "box8": "C5,4"}]', cost: 7.0, lower_bound: 7.0, bound_method: 'max over boxes of Manhattan
    distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 5
cols: 5
initial: {box1: 'C4,3', box2: 'C3,1', box3: 'C5,2', box4: 'C1,5', box5: 'C4,5', box6: 'C1,4', box7: 'C2,3',
  box8: 'C2,5'}
goal: {box1: 'C2,5', box2: 'C5,5', box3: 'C4,4', box4: 'C1,5', box5: 'C4,3', box6: 'C4,2', box7: 'C2,2',
  box8: 'C5,4'}
