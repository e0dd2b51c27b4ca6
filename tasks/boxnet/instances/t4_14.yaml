task: boxnet
id: t4_14
tier: 4
seed: 1400016
reference: {answer: '[{"Agent[1.5, 1.5]": "move(box_blue, square[1.5, 0.5])", "Agent[0.5, 1.5]": "move(box_green,
    square[1.5, 1.5])"}, {"Agent[1.5, 0.5]": "move(box_blue, square[0.5, 0.5])", "Agent[0.5, 1.5]": "move(box_red,
    square[0.5, 0.5])", "Agent[1.5, 1.5]": "move(box_green, square[1.5, 0.5])"}, {"Agent[0.5, 0.5]": "move(box_blue,
    target_blue)"}, {"Agent[0.5, 0.5]": "move(box_red, target_red)", "Agent[1.5, 0.5]": "move(box_green,
    target_green)"}]', cost: 4.0, lower_bound: 4.0, bound_method: 'lexicographic A* (steps, actions) with
    consistent bound max/sum of (distance + 1), search exhausted below the optimum', proven: true, solver: astar,
  seconds: 0.001}
rows: 2
cols: 2
boxes:
  blue: [1.5, 1.5]
  red: [0.5, 1.5]
  green: [0.5, 1.5]
targets:
  blue: [0.5, 0.5]
  red: [0.5, 0.5]
  green: [1.5, 0.5]
