task: boxnet3d
id: t2_12
tier: 2
seed: 208313
reference: {answer: 'pick_place(arm_2, box_red, border_1_2)

    pick_place(arm_1, box_red, bowl_red)

    pick_place(arm_2, box_yellow, bowl_yellow)

    pick_place(arm_3, box_cyan, border_2_3)

    pick_place(arm_2, box_cyan, bowl_cyan)

    pick_place(arm_3, box_green, bowl_green)', cost: 6.0, lower_bound: 6.0, bound_method: sum of per-box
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
    position: [0.906, 0.085]
  box_yellow:
    color: yellow
    position: [0.449, 0.085]
  box_green:
    color: green
    position: [1.11, 0.014]
  box_cyan:
    color: cyan
    position: [1.184, 0.225]
bowls:
  bowl_red:
    color: red
    center: [0.075, 0.071]
    radius: 0.055
  bowl_yellow:
    color: yellow
    center: [0.771, 0.109]
    radius: 0.055
  bowl_green:
    color: green
    center: [1.277, 0.155]
    radius: 0.055
  bowl_cyan:
    color: cyan
    center: [0.581, 0.102]
    radius: 0.055
box_size: 0.05
border_capacity: 4
