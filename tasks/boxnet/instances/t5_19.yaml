task: boxnet
id: t5_19
tier: 5
seed: 1500021
reference: {answer: '[{"Agent[1.5, 0.5]": "move(box_green, square[0.5, 0.5])", "Agent[1.5, 1.5]": "move(box_blue,
    square[1.5, 0.5])"}, {"Agent[0.5, 0.5]": "move(box_green, square[0.5, 1.5])", "Agent[1.5, 0.5]": "move(box_blue,
    target_blue)", "Agent[1.5, 1.5]": "move(box_red, square[0.5, 1.5])"}, {"Agent[0.5, 1.5]": "move(box_green,
    square[0.5, 2.5])"}, {"Agent[0.5, 1.5]": "move(box_red, target_red)", "Agent[0.5, 2.5]": "move(box_green,
    target_green)"}]', cost: 4.0, lower_bound: 4.0, bound_method: 'max over boxes of (Manhattan distance
    + 1), met by a greedy plan', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 2
cols: 3
boxes:
  blue: [1.5, 1.5]
  red: [1.5, 1.5]
  green: [1.5, 0.5]
targets:
  blue: [1.5, 0.5]
  red: [0.5, 1.5]
  green: [0.5, 2.5]
