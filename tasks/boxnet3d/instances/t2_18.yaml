task: boxnet3d
id: t2_18
tier: 2
seed: 208319
reference: {answer: 'pick_place(arm_3, box_blue, bowl_blue)

    pick_place(arm_2, box_cyan, bowl_cyan)

    pick_place(arm_2, box_green, bowl_green)

    pick_place(arm_1, box_red, bowl_red)', cost: 4.0, lower_bound: 4.0, bound_method: sum of per-box shortest
    paths on the region graph (each action moves one box), proven: true, solver: networkx BFS per box,
  seconds: 0.0004}
arms:
  arm_1:
    base: [0.225, -0.42]
    reach: [region_1, border_1_2]
  arm_2:
    base: [0.675, -0.42]
    reach: [border_1_2, region_2, border_2_3]
  arm_3:
    base: [1.125, -0.42]
    reach: [border_2_3, region_3]
zones:
  region_1:
    kind: region
    rect: [0.0, -0.15, 0.4, 0.32]
  border_1_2:
    kind: border
    rect: [0.4, -0.15, 0.5, 0.32]
  region_2:
    kind: region
    rect: [0.5, -0.15, 0.85, 0.32]
  border_2_3:
    kind: border
    rect: [0.85, -0.15, 0.95, 0.32]
  region_3:
    kind: region
    rect: [0.95, -0.15, 1.35, 0.32]
boxes:
  box_red:
    color: red
    position: [0.3, 0.264]
  box_green:
    color: green
    position: [0.769, 0.252]
  box_cyan:
    color: cyan
    position: [0.722, 0.149]
  box_blue:
    color: blue
    position: [1.054, 0.012]
bowls:
  bowl_red:
    color: red
    center: [0.29, 0.033]
    radius: 0.055
  bowl_green:
    color: green
    center: [0.747, 0.04]
    radius: 0.055
  bowl_cyan:
    color: cyan
    center: [0.592, 0.123]
    radius: 0.055
  bowl_blue:
    color: blue
    center: [1.192, 0.174]
    radius: 0.055
box_size: 0.05
border_capacity: 4
