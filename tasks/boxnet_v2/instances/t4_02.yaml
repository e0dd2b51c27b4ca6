task: boxnet_v2
id: t4_02
tier: 4
seed: 2400003
reference: {answer: '[{"box1": "C1,7", "box2": "C2,7", "box3": "C1,2", "box4": "C2,5"}, {"box1": "C2,7",
    "box2": "C2,6", "box3": "C1,3", "box4": "C2,6"}, {"box1": "C2,6", "box2": "C2,5", "box3": "C1,3",
    "box4": "C2,6"}, {"box1": "C2,6", "box2": "C2,5", "box3": "C1,3", "box4": "C2,7"}]', cost: 4.0, lower_bound: 4.0,
  bound_method: CP-SAT time-expanded model infeasible for every horizon from the distance bound 2 to 2
    steps; greedy plan meets it (states = steps + 1), proven: true, solver: greedy+cpsat, seconds: 0.0011}
rows: 2
cols: 8
initial: {box1: 'C1,7', box2: 'C2,7', box3: 'C1,2', box4: 'C2,5'}
goal: {box1: 'C2,6', box2: 'C2,5', box3: 'C1,3', box4: 'C2,7'}
