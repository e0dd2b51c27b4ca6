task: boxnet
id: t5_12
tier: 5
seed: 1500014
reference: {answer: '[{"Agent[1.5, 0.5]": "move(box_blue, square[1.5, 1.5])"}, {"Agent[1.5, 0.5]": "move(box_red,
    square[0.5, 0.5])"}, {"Agent[1.5, 1.5]": "move(box_blue, target_blue)", "Agent[0.5, 0.5]": "move(box_red,
    target_red)", "Agent[1.5, 2.5]": "move(box_green, target_green)"}]', cost: 3.0, lower_bound: 3.0,
  bound_method: 'lexicographic A* (steps, actions) with consistent bound max/sum of (distance + 1), search
    exhausted below the optimum', proven: true, solver: astar, seconds: 0.0006}
rows: 2
cols: 3
boxes:
  blue: [1.5, 0.5]
  red: [1.5, 0.5]
  green: [1.5, 2.5]
targets:
  blue: [1.5, 1.5]
  red: [0.5, 0.5]
  green: [1.5, 2.5]
