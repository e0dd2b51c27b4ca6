task: boxnet3d
id: t2_09
tier: 2
seed: 208310
reference: {answer: 'pick_place(arm_2, box_magenta, bowl_magenta)

    pick_place(arm_2, box_red, border_2_3)

    pick_place(arm_3, box_red, bowl_red)

    pick_place(arm_3, box_yellow, bowl_yellow)

    pick_place(arm_1, box_blue, bowl_blue)', cost: 5.0, lower_bound: 5.0, bound_method: sum of per-box
    shortest paths on the region graph (each action moves one box), proven: true, solver: networkx BFS
    per box, seconds: 0.0004}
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
    position: [0.455, 0.17]
  box_yellow:
    color: yellow
    position: [0.894, 0.17]
  box_blue:
    color: blue
    position: [0.263, 0.051]
  box_magenta:
    color: magenta
    position: [0.902, 0.0]
bowls:
  bowl_red:
    color: red
    center: [1.202, 0.084]
    radius: 0.055
  bowl_yellow:
    color: yellow
    center: [1.099, 0.197]
    radius: 0.055
  bowl_blue:
    color: blue
    center: [0.175, 0.107]
    radius: 0.055
  bowl_magenta:
    color: magenta
    center: [0.599, 0.018]
    radius: 0.055
box_size: 0.05
border_capacity: 4
