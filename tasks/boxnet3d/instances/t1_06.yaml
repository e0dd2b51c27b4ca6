task: boxnet3d
id: t1_06
tier: 1
seed: 108307
reference: {answer: 'pick_place(arm_2, box_blue, bowl_blue)

    pick_place(arm_1, box_cyan, bowl_cyan)

    pick_place(arm_2, box_green, bowl_green)', cost: 3.0, lower_bound: 3.0, bound_method: sum of per-box
    shortest paths on the region graph (each action moves one box), proven: true, solver: networkx BFS
    per box, seconds: 0.0001}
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
  box_green:
    color: green
    position: [0.765, 0.188]
  box_cyan:
    color: cyan
    position: [0.15, 0.115]
  box_blue:
    color: blue
    position: [0.451, 0.17]
bowls:
  bowl_green:
    color: green
    center: [0.662, 0.136]
    radius: 0.055
  bowl_cyan:
    color: cyan
    center: [0.291, 0.129]
    radius: 0.055
  bowl_blue:
    color: blue
    center: [0.83, 0.067]
    radius: 0.055
box_size: 0.05
border_capacity: 4
