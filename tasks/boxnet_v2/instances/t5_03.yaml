task: boxnet_v2
id: t5_03
tier: 5
seed: 2500004
reference: {answer: '[{"box1": "C3,3", "box2": "C5,3", "box3": "C2,5", "box4": "C5,1", "box5": "C2,4",
    "box6": "C4,1", "box7": "C1,1", "box8": "C5,2"}, {"box1": "C3,4", "box2": "C5,2", "box3": "C2,4",
    "box4": "C4,1", "box5": "C2,3", "box6": "C4,2", "box7": "C1,1", "box8": "C4,2"}, {"box1": "C2,4",
    "box2": "C5,1", "box3": "C1,4", "box4": "C4,1", "box5": "C2,2", "box6": "C4,2", "box7": "C1,1", "box8":
    "C3,2"}, {"box1": "C1,4", "box2": "C4,1", "box3": "C1,4", "box4": "C4,2", "box5": "C2,2", "box6":
    "C4,3", "box7": "C1,1", "box8": "C3,2"}, {"box1": "C1,4", "box2": "C3,1", "box3": "C1,3", "box4":
    "C4,3", "box5": "C3,2", "box6": "C3,3", "box7": "C1,1", "box8": "C2,2"}, {"box1": "C2,4", "box2":
    "C2,1", "box3": "C1,3", "box4": "C5,3", "box5": "C4,2", "box6": "C3,4", "box7": "C1,2", "box8": "C2,3"}]',
  cost: 6.0, lower_bound: 6.0, bound_method: 'max over boxes of Manhattan distance, met by CP-SAT (states
    = steps + 1)', proven: true, solver: cpsat, seconds: 0.0387}
rows: 5
cols: 5
initial: {box1: 'C3,3', box2: 'C5,3', box3: 'C2,5', box4: 'C5,1', box5: 'C2,4', box6: 'C4,1', box7: 'C1,1',
  box8: 'C5,2'}
goal: {box1: 'C2,4', box2: 'C2,1', box3: 'C1,3', box4: 'C5,3', box5: 'C4,2', box6: 'C3,4', box7: 'C1,2',
  box8: 'C2,3'}
