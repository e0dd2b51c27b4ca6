task: boxnet
id: t7_01
tier: 7
seed: 1700002
reference: {answer: '[{"Agent[0.5, 2.5]": "move(box_red, square[1.5, 2.5])", "Agent[2.5, 2.5]": "move(box_green,
    square[2.5, 1.5])"}, {"Agent[0.5, 0.5]": "move(box_blue, square[1.5, 0.5])", "Agent[1.5, 2.5]": "move(box_red,
    square[2.5, 2.5])", "Agent[2.5, 1.5]": "move(box_green, square[1.5, 1.5])"}, {"Agent[1.5, 0.5]": "move(box_blue,
    square[2.5, 0.5])", "Agent[2.5, 2.5]": "move(box_red, square[3.5, 2.5])", "Agent[1.5, 1.5]": "move(box_green,
    square[0.5, 1.5])"}, {"Agent[2.5, 0.5]": "move(box_blue, square[2.5, 1.5])", "Agent[3.5, 2.5]": "move(box_red,
    square[3.5, 3.5])", "Agent[0.5, 1.5]": "move(box_green, square[0.5, 0.5])"}, {"Agent[2.5, 1.5]": "move(box_blue,
    target_blue)", "Agent[3.5, 3.5]": "move(box_red, target_red)", "Agent[0.5, 0.5]": "move(box_green,
    target_green)"}]', cost: 5.0, lower_bound: 5.0, bound_method: 'lexicographic A* (steps, actions) with
    consistent bound max/sum of (distance + 1), search exhausted below the optimum', proven: true, solver: astar,
  seconds: 0.0044}
rows: 4
cols: 4
boxes:
  blue: [0.5, 0.5]
  red: [0.5, 2.5]
  green: [2.5, 2.5]
targets:
  blue: [2.5, 1.5]
  red: [3.5, 3.5]
  green: [0.5, 0.5]
