task: boxnet_v2
id: t6_02
tier: 6
seed: 2600003
reference: {answer: '[{"box1": "C1,3", "box2": "C1,2", "box3": "C2,5"}, {"box1": "C1,4", "box2": "C1,3",
    "box3": "C2,4"}, {"box1": "C2,4", "box2": "C1,4", "box3": "C2,3"}, {"box1": "C2,5", "box2": "C2,4",
    "box3": "C2,2"}, {"box1": "C2,6", "box2": "C2,5", "box3": "C2,1"}]', cost: 5.0, lower_bound: 5.0,
  bound_method: 'max over boxes of Manhattan distance, met by CP-SAT (states = steps + 1)', proven: true,
  solver: cpsat, seconds: 0.002}
rows: 2
cols: 8
initial: {box1: 'C1,3', box2: 'C1,2', box3: 'C2,5'}
goal: {box1: 'C2,6', box2: 'C2,5', box3: 'C2,1'}
