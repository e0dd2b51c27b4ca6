task: boxnet3d
id: t2_19
tier: 2
seed: 208320
reference: {answer: 'pick_place(arm_2, box_cyan, bowl_cyan)

    pick_place(arm_3, box_blue, border_2_3)

    pick_place(arm_2, box_blue, border_1_2)

    pick_place(arm_1, box_blue, bowl_blue)

    pick_place(arm_1, box_magenta, border_1_2)

    pick_place(arm_2, box_magenta, bowl_magenta)

    pick_place(arm_3, box_yellow, bowl_yellow)', cost: 7.0, lower_bound: 7.0, bound_method: sum of per-box
    shortest paths on the region graph (each action moves one box), proven: true, solver: networkx BFS
    per box, seconds: 0.0124}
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
    position: [1.151, 0.069]
  box_cyan:
    color: cyan
    position: [0.448, 0.17]
  box_blue:
    color: blue
    position: [1.301, 0.231]
  box_magenta:
    color: magenta
    position: [0.055, 0.071]
bowls:
  bowl_yellow:
    color: yellow
    center: [1.148, 0.202]
    radius: 0.055
  bowl_cyan:
    color: cyan
    center: [0.702, 0.041]
    radius: 0.055
  bowl_blue:
    color: blue
    center: [0.282, 0.211]
    radius: 0.055
  bowl_magenta:
    color: magenta
    center: [0.568, 0.226]
    radius: 0.055
box_size: 0.05
border_capacity: 4
