task: boxnet_v2
id: t5_00
tier: 5
seed: 2500001
reference: {answer: '[{"box1": "C2,5", "box2": "C1,3", "box3": "C1,2", "box4": "C5,4"}, {"box1": "C2,4",
    "box2": "C2,3", "box3": "C2,2", "box4": "C5,3"}, {"box1": "C2,3", "box2": "C3,3", "box3": "C3,2",
    "box4": "C5,2"}, {"box1": "C2,2", "box2": "C2,3", "box3": "C3,3", "box4": "C5,1"}, {"box1": "C2,2",
    "box2": "C3,3", "box3": "C4,3", "box4": "C4,1"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'max
    over boxes of Manhattan distance, met by CP-SAT (states = steps + 1)', proven: true, solver: cpsat,
  seconds: 0.0071}
rows: 5
cols: 5
initial: {box1: 'C2,5', box2: 'C1,3', box3: 'C1,2', box4: 'C5,4'}
goal: {box1: 'C2,2', box2: 'C3,3', box3: 'C4,3', box4: 'C4,1'}
