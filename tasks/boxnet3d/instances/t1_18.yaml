task: boxnet3d
id: t1_18
tier: 1
seed: 108319
reference: {answer: 'pick_place(arm_2, box_green, bowl_green)

    pick_place(arm_2, box_cyan, border_1_2)

    pick_place(arm_1, box_cyan, bowl_cyan)

    pick_place(arm_2, box_red, bowl_red)', cost: 4.0, lower_bound: 4.0, bound_method: sum of per-box shortest
    paths on the region graph (each action moves one box), proven: true, solver: networkx BFS per box,
  seconds: 0.0002}
arms:
  arm_1:
    base: [0.225, -0.42]
    reach: [region_1, border_1_2]
  arm_2:
    base: [0.675, -0.42]
    reach: [border_1_2, region_2]
zones:
  region_1:
    kind: region
    rect: [0.0, -0.15, 0.4, 0.32]
  border_1_2:
    kind: border
    rect: [0.4, -0.15, 0.5, 0.32]
  region_2:
    kind: region
    rect: [0.5, -0.15, 0.9, 0.32]
boxes:
  box_red:
    color: red
    position: [0.665, 0.229]
  box_green:
    color: green
    position: [0.445, 0.255]
  box_cyan:
    color: cyan
    position: [0.812, 0.23]
bowls:
  bowl_red:
    color: red
    center: [0.829, 0.065]
    radius: 0.055
  bowl_green:
    color: green
    center: [0.583, 0.062]
    radius: 0.055
  bowl_cyan:
    color: cyan
    center: [0.215, 0.189]
    radius: 0.055
box_size: 0.05
border_capacity: 4
