task: boxnet_v2
id: t2_18
tier: 2
seed: 2200019
reference: {answer: '[{"box1": "C1,6", "box2": "C3,3", "box3": "C3,2", "box4": "C3,5"}, {"box1": "C1,5",
    "box2": "C2,3", "box3": "C2,2", "box4": "C3,4"}, {"box1": "C1,4", "box2": "C2,2", "box3": "C2,3",
    "box4": "C3,4"}, {"box1": "C1,3", "box2": "C2,2", "box3": "C2,4", "box4": "C3,4"}, {"box1": "C1,3",
    "box2": "C2,2", "box3": "C2,5", "box4": "C3,4"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'max
    over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound,
  seconds: 0.0001}
rows: 4
cols: 6
initial: {box1: 'C1,6', box2: 'C3,3', box3: 'C3,2', box4: 'C3,5'}
goal: {box1: 'C1,3', box2: 'C2,2', box3: 'C2,5', box4: 'C3,4'}
