task: boxnet3d
id: t1_00
tier: 1
seed: 108301
reference: {answer: 'pick_place(arm_2, box_blue, bowl_blue)

    pick_place(arm_1, box_red, bowl_red)

    pick_place(arm_1, box_magenta, bowl_magenta)', cost: 3.0, lower_bound: 3.0, bound_method: sum of per-box
    shortest paths on the region graph (each action moves one box), proven: true, solver: networkx BFS
    per box, seconds: 0.0007}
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
  box_red:
    color: red
    position: [0.441, 0.17]
  box_blue:
    color: blue
    position: [0.456, 0.0]
  box_magenta:
    color: magenta
    position: [0.263, -0.003]
bowls:
  bowl_red:
    color: red
    center: [0.101, 0.15]
    radius: 0.055
  bowl_blue:
    color: blue
    center: [0.821, 0.117]
    radius: 0.055
  bowl_magenta:
    color: magenta
    center: [0.289, 0.167]
    radius: 0.055
box_size: 0.05
border_capacity: 4
