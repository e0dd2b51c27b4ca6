task: boxnet_v2
id: t2_02
tier: 2
seed: 2200003
reference: {answer: '[{"box1": "C2,3", "box2": "C3,3", "box3": "C4,1", "box4": "C4,3"}, {"box1": "C1,3",
    "box2": "C2,3", "box3": "C3,1", "box4": "C3,3"}, {"box1": "C1,2", "box2": "C2,3", "box3": "C3,1",
    "box4": "C2,3"}, {"box1": "C1,1", "box2": "C2,3", "box3": "C3,1", "box4": "C1,3"}, {"box1": "C1,1",
    "box2": "C2,3", "box3": "C3,1", "box4": "C1,4"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'max
    over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound,
  seconds: 0.0001}
rows: 4
cols: 6
initial: {box1: 'C2,3', box2: 'C3,3', box3: 'C4,1', box4: 'C4,3'}
goal: {box1: 'C1,1', box2: 'C2,3', box3: 'C3,1', box4: 'C1,4'}
