task: boxnet
id: t3_19
tier: 3
seed: 1300020
reference: {answer: '[{"Agent[0.5, 0.5]": "move(box_blue, square[0.5, 1.5])", "Agent[0.5, 1.5]": "move(box_green,
    square[0.5, 2.5])"}, {"Agent[0.5, 0.5]": "move(box_red, target_red)", "Agent[0.5, 1.5]": "move(box_blue,
    square[0.5, 2.5])", "Agent[0.5, 2.5]": "move(box_green, target_green)"}, {"Agent[0.5, 2.5]": "move(box_blue,
    square[0.5, 3.5])"}, {"Agent[0.5, 3.5]": "move(box_blue, target_blue)"}]', cost: 4.0, lower_bound: 4.0,
  bound_method: 'max over boxes of (Manhattan distance + 1), met by a greedy plan', proven: true, solver: greedy+bound,
  seconds: 0.0001}
rows: 1
cols: 4
boxes:
  blue: [0.5, 0.5]
  red: [0.5, 0.5]
  green: [0.5, 1.5]
targets:
  blue: [0.5, 3.5]
  red: [0.5, 0.5]
  green: [0.5, 2.5]
