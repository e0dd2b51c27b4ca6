task: boxnet3d
id: t1_05
tier: 1
seed: 108306
reference: {answer: 'pick_place(arm_2, box_yellow, bowl_yellow)

    pick_place(arm_1, box_cyan, border_1_2)

    pick_place(arm_2, box_cyan, bowl_cyan)

    pick_place(arm_1, box_green, bowl_green)', cost: 4.0, lower_bound: 4.0, bound_method: sum of per-box
    shortest paths on the region graph (each action moves one box), proven: true, solver: networkx BFS
    per box, seconds: 0.0002}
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
  box_yellow:
    color: yellow
    position: [0.453, 0.255]
  box_green:
    color: green
    position: [0.314, 0.006]
  box_cyan:
    color: cyan
    position: [0.288, 0.229]
bowls:
  bowl_yellow:
    color: yellow
    center: [0.788, 0.23]
    radius: 0.055
  bowl_green:
    color: green
    center: [0.099, 0.197]
    radius: 0.055
  bowl_cyan:
    color: cyan
    center: [0.769, 0.037]
    radius: 0.055
box_size: 0.05
border_capacity: 4
