task: boxnet3d
id: t1_15
tier: 1
seed: 108316
reference: {answer: 'pick_place(arm_1, box_blue, bowl_blue)

    pick_place(arm_2, box_green, border_1_2)

    pick_place(arm_1, box_green, bowl_green)

    pick_place(arm_2, box_yellow, bowl_yellow)', cost: 4.0, lower_bound: 4.0, bound_method: sum of per-box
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
    position: [0.58, 0.214]
  box_green:
    color: green
    position: [0.827, 0.002]
  box_blue:
    color: blue
    position: [0.444, 0.0]
bowls:
  bowl_yellow:
    color: yellow
    center: [0.686, 0.18]
    radius: 0.055
  bowl_green:
    color: green
    center: [0.191, 0.042]
    radius: 0.055
  bowl_blue:
    color: blue
    center: [0.277, 0.199]
    radius: 0.055
box_size: 0.05
border_capacity: 4
