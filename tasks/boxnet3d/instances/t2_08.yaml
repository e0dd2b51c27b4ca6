task: boxnet3d
id: t2_08
tier: 2
seed: 208309
reference: {answer: 'pick_place(arm_2, box_green, bowl_green)

    pick_place(arm_2, box_cyan, bowl_cyan)

    pick_place(arm_2, box_red, border_1_2)

    pick_place(arm_1, box_red, bowl_red)

    pick_place(arm_1, box_yellow, border_1_2)

    pick_place(arm_2, box_yellow, border_2_3)

    pick_place(arm_3, box_yellow, bowl_yellow)', cost: 7.0, lower_bound: 7.0, bound_method: sum of per-box
    shortest paths on the region graph (each action moves one box), proven: true, solver: networkx BFS
    per box, seconds: 0.0002}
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
    position: [0.684, 0.252]
  box_yellow:
    color: yellow
    position: [0.364, 0.136]
  box_green:
    color: green
    position: [0.893, 0.17]
  box_cyan:
    color: cyan
    position: [0.601, 0.034]
bowls:
  bowl_red:
    color: red
    center: [0.125, 0.22]
    radius: 0.055
  bowl_yellow:
    color: yellow
    center: [1.127, 0.111]
    radius: 0.055
  bowl_green:
    color: green
    center: [0.767, 0.08]
    radius: 0.055
  bowl_cyan:
    color: cyan
    center: [0.59, 0.192]
    radius: 0.055
box_size: 0.05
border_capacity: 4
