task: boxnet
id: t5_14
tier: 5
seed: 1500016
reference: {answer: '[{"Agent[0.5, 1.5]": "move(box_blue, square[0.5, 2.5])", "Agent[1.5, 1.5]": "move(box_red,
    square[1.5, 0.5])", "Agent[1.5, 2.5]": "move(box_green, target_green)"}, {"Agent[0.5, 2.5]": "move(box_blue,
    target_blue)", "Agent[1.5, 0.5]": "move(box_red, target_red)"}]', cost: 2.0, lower_bound: 2.0, bound_method: 'max
    over boxes of (Manhattan distance + 1), met by a greedy plan', proven: true, solver: greedy+bound,
  seconds: 0.0}
rows: 2
cols: 3
boxes:
  blue: [0.5, 1.5]
  red: [1.5, 1.5]
  green: [1.5, 2.5]
targets:
  blue: [0.5, 2.5]
  red: [1.5, 0.5]
  green: [1.5, 2.5]
