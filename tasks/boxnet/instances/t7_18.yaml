task: boxnet
id: t7_18
tier: 7
seed: 1700019
reference: {answer: '[{"Agent[3.5, 2.5]": "move(box_blue, square[2.5, 2.5])", "Agent[1.5, 0.5]": "move(box_green,
    square[1.5, 1.5])"}, {"Agent[2.5, 2.5]": "move(box_blue, square[2.5, 1.5])", "Agent[2.5, 0.5]": "move(box_red,
    square[3.5, 0.5])", "Agent[1.5, 1.5]": "move(box_green, square[2.5, 1.5])"}, {"Agent[2.5, 1.5]": "move(box_blue,
    target_blue)"}, {"Agent[3.5, 0.5]": "move(box_red, target_red)", "Agent[2.5, 1.5]": "move(box_green,
    target_green)"}]', cost: 4.0, lower_bound: 4.0, bound_method: 'lexicographic A* (steps, actions) with
    consistent bound max/sum of (distance + 1), search exhausted below the optimum', proven: true, solver: astar,
  seconds: 0.0036}
rows: 4
cols: 4
boxes:
  blue: [3.5, 2.5]
  red: [2.5, 0.5]
  green: [1.5, 0.5]
targets:
  blue: [2.5, 1.5]
  red: [3.5, 0.5]
  green: [2.5, 1.5]
