task: boxnet3d
id: t2_14
tier: 2
seed: 208315
reference: {answer: 'pick_place(arm_2, box_yellow, bowl_yellow)

    pick_place(arm_3, box_blue, border_2_3)

    pick_place(arm_2, box_blue, border_1_2)

    pick_place(arm_1, box_blue, bowl_blue)

    pick_place(arm_3, box_green, border_2_3)

    pick_place(arm_2, box_green, bowl_green)

    pick_place(arm_1, box_magenta, border_1_2)

    pick_place(arm_2, box_magenta, border_2_3)

    pick_place(arm_3, box_magenta, bowl_magenta)', cost: 9.0, lower_bound: 9.0, bound_method: sum of per-box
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
  box_yellow:
    color: yellow
    position: [0.903, 0.17]
  box_green:
    color: green
    position: [1.004, 0.212]
  box_blue:
    color: blue
    position: [1.181, -0.001]
  box_magenta:
    color: magenta
    position: [0.136, 0.1]
bowls:
  bowl_yellow:
    color: yellow
    center: [0.779, 0.023]
    radius: 0.055
  bowl_green:
    color: green
    center: [0.598, 0.103]
    radius: 0.055
  bowl_blue:
    color: blue
    center: [0.228, 0.024]
    radius: 0.055
  bowl_magenta:
    color: magenta
    center: [1.085, 0.111]
    radius: 0.055
box_size: 0.05
border_capacity: 4
