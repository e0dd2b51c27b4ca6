task: boxnet
id: t7_06
tier: 7
seed: 1700007
reference: {answer: '[{"Agent[1.5, 2.5]": "move(box_red, square[2.5, 2.5])", "Agent[1.5, 3.5]": "move(box_green,
    square[2.5, 3.5])", "Agent[2.5, 2.5]": "move(box_blue, square[3.5, 2.5])"}, {"Agent[2.5, 2.5]": "move(box_red,
    square[2.5, 1.5])", "Agent[2.5, 3.5]": "move(box_green, square[3.5, 3.5])", "Agent[3.5, 2.5]": "move(box_blue,
    target_blue)"}, {"Agent[2.5, 1.5]": "move(box_red, square[2.5, 0.5])", "Agent[3.5, 3.5]": "move(box_green,
    square[3.5, 2.5])"}, {"Agent[2.5, 0.5]": "move(box_red, target_red)", "Agent[3.5, 2.5]": "move(box_green,
    square[3.5, 1.5])"}, {"Agent[3.5, 1.5]": "move(box_green, target_green)"}]', cost: 5.0, lower_bound: 5.0,
  bound_method: 'max over boxes of (Manhattan distance + 1), met by a greedy plan', proven: true, solver: greedy+bound,
  seconds: 0.0001}
rows: 4
cols: 4
boxes:
  blue: [2.5, 2.5]
  red: [1.5, 2.5]
  green: [1.5, 3.5]
targets:
  blue: [3.5, 2.5]
  red: [2.5, 0.5]
  green: [3.5, 1.5]
