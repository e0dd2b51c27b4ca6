task: boxnet
id: t7_09
tier: 7
seed: 1700010
reference: {answer: '[{"Agent[2.5, 0.5]": "move(box_green, target_green)", "Agent[2.5, 3.5]": "move(box_blue,
    target_blue)", "Agent[3.5, 0.5]": "move(box_red, square[2.5, 0.5])"}, {"Agent[2.5, 0.5]": "move(box_red,
    square[1.5, 0.5])"}, {"Agent[1.5, 0.5]": "move(box_red, square[1.5, 1.5])"}, {"Agent[1.5, 1.5]": "move(box_red,
    target_red)"}]', cost: 4.0, lower_bound: 4.0, bound_method: 'max over boxes of (Manhattan distance
    + 1), met by a greedy plan', proven: true, solver: greedy+bound, seconds: 0.0001}
rows: 4
cols: 4
boxes:
  blue: [2.5, 3.5]
  red: [3.5, 0.5]
  green: [2.5, 0.5]
targets:
  blue: [2.5, 3.5]
  red: [1.5, 1.5]
  green: [2.5, 0.5]
