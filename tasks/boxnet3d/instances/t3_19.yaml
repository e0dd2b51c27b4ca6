task: boxnet3d
id: t3_19
tier: 3
seed: 308320
reference: {answer: 'pick_place(arm_2, box_blue, border_1_2)

    pick_place(arm_1, box_blue, bowl_blue)

    pick_place(arm_5, box_cyan, border_4_5)

    pick_place(arm_4, box_cyan, border_3_4)

    pick_place(arm_3, box_cyan, border_2_3)

    pick_place(arm_2, box_cyan, bowl_cyan)

    pick_place(arm_2, box_magenta, border_2_3)

    pick_place(arm_3, box_magenta, bowl_magenta)

    pick_place(arm_4, box_red, border_4_5)

    pick_place(arm_5, box_red, bowl_red)

    pick_place(arm_3, box_green, border_3_4)

    pick_place(arm_4, box_green, bowl_green)

    pick_place(arm_5, box_yellow, border_5_6)

    pick_place(arm_6, box_yellow, bowl_yellow)', cost: 14.0, lower_bound: 14.0, bound_method: sum of per-box
    shortest paths on the region graph (each action moves one box), proven: true, solver: networkx BFS
    per box, seconds: 0.0003}
arms:
  arm_1:
    base: [0.225, -0.42]
    reach: [region_1, border_1_2]
  arm_2:
    base: [0.675, -0.42]
    reach: [border_1_2, region_2, border_2_3]
  arm_3:
    base: [1.125, -0.42]
    reach: [border_2_3, region_3, border_3_4]
  arm_4:
    base: [1.575, -0.42]
    reach: [border_3_4, region_4, border_4_5]
  arm_5:
    base: [2.025, -0.42]
    reach: [border_4_5, region_5, border_5_6]
  arm_6:
    base: [2.475, -0.42]
    reach: [border_5_6, region_6]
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
    rect: [0.95, -0.15, 1.3, 0.32]
  border_3_4:
    kind: border
    rect: [1.3, -0.15, 1.4, 0.32]
  region_4:
    kind: region
    rect: [1.4, -0.15, 1.75, 0.32]
  border_4_5:
    kind: border
    rect: [1.75, -0.15, 1.85, 0.32]
  region_5:
    kind: region
    rect: [1.85, -0.15, 2.2, 0.32]
  border_5_6:
    kind: border
    rect: [2.2, -0.15, 2.3, 0.32]
  region_6:
    kind: region
    rect: [2.3, -0.15, 2.7, 0.32]
boxes:
  box_red:
    color: red
    position: [1.356, 0.17]
  box_yellow:
    color: yellow
    position: [1.937, -0.012]
  box_green:
    color: green
    position: [1.016, 0.21]
  box_cyan:
    color: cyan
    position: [2.249, 0.0]
  box_blue:
    color: blue
    position: [0.898, 0.17]
  box_magenta:
    color: magenta
    position: [0.445, 0.255]
bowls:
  bowl_red:
    color: red
    center: [2.028, 0.138]
    radius: 0.055
  bowl_yellow:
    color: yellow
    center: [2.416, 0.118]
    radius: 0.055
  bowl_green:
    color: green
    center: [1.482, 0.154]
    radius: 0.055
  bowl_cyan:
    color: cyan
    center: [0.573, 0.133]
    radius: 0.055
  bowl_blue:
    color: blue
    center: [0.244, 0.169]
    radius: 0.055
  bowl_magenta:
    color: magenta
    center: [1.116, 0.202]
    radius: 0.055
box_size: 0.05
border_capacity: 4
