task: boxnet
id: t1_10
tier: 1
seed: 1100024
reference: {answer: '[{"Agent[0.5, 0.5]": "move(box_red, target_red)", "Agent[0.5, 1.5]": "move(box_green,
    square[0.5, 0.5])"}, {"Agent[0.5, 0.5]": "move(box_green, target_green)", "Agent[0.5, 1.5]": "move(box_blue,
    target_blue)"}]', cost: 2.0, lower_bound: 2.0, bound_method: 'max over boxes of (Manhattan distance
    + 1), met by a greedy plan', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 1
cols: 2
boxes:
  blue: [0.5, 1.5]
  red: [0.5, 0.5]
  green: [0.5, 1.5]
targets:
  blue: [0.5, 1.5]
  red: [0.5, 0.5]
  green: [0.5, 0.5]
