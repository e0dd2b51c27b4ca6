task: boxnet_v2
id: t5_06
tier: 5
seed: 2500007
reference: {answer: '[{"box1": "C4,2", "box2": "C5,3", "box3": "C5,2", "box4": "C3,4", "box5": "C1,2"},
    {"box1": "C3,2", "box2": "C4,3", "box3": "C5,3", "box4": "C2,4", "box5": "C1,2"}, {"box1": "C3,3",
    "box2": "C4,4", "box3": "C5,4", "box4": "C2,4", "box5": "C1,2"}, {"box1": "C3,4", "box2": "C4,4",
    "box3": "C5,4", "box4": "C2,4", "box5": "C1,2"}]', cost: 4.0, lower_bound: 4.0, bound_method: 'max
    over boxes of Manhattan distance, met by a greedy plan (states = steps + 1)', proven: true, solver: greedy+bound,
  seconds: 0.0001}
rows: 5
cols: 5
initial: {box1: 'C4,2', box2: 'C5,3', box3: 'C5,2', box4: 'C3,4', box5: 'C1,2'}
goal: {box1: 'C3,4', box2: 'C4,4', box3: 'C5,4', box4: 'C2,4', box5: 'C1,2'}
