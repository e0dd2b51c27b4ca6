task: boxnet
id: t1_04
tier: 1
seed: 1100006
reference: {answer: '[{"Agent[0.5, 1.5]": "move(box_blue, square[0.5, 0.5])"}, {"Agent[0.5, 1.5]": "move(box_red,
    target_red)"}, {"Agent[0.5, 0.5]": "move(box_blue, target_blue)", "Agent[0.5, 1.5]": "move(box_green,
    target_green)"}]', cost: 3.0, lower_bound: 3.0, bound_method: 'lexicographic A* (steps, actions) with
    consistent bound max/sum of (distance + 1), search exhausted below the optimum', proven: true, solver: astar,
  seconds: 0.0002}
rows: 1
cols: 2
boxes:
  blue: [0.5, 1.5]
  red: [0.5, 1.5]
  green: [0.5, 1.5]
targets:
  blue: [0.5, 0.5]
  red: [0.5, 1.5]
  green: [0.5, 1.5]
