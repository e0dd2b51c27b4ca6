task: boxnet3d
id: t1_02
tier: 1
seed: 108303
reference: {answer: 'pick_place(arm_2, box_cyan, border_1_2)

    pick_place(arm_1, box_cyan, bowl_cyan)

    pick_place(arm_1, box_green, border_1_2)

    pick_place(arm_2, box_green, bowl_green)

    pick_place(arm_2, box_magenta, border_1_2)

    pick_place(arm_1, box_magenta, bowl_magenta)', cost: 6.0, lower_bound: 6.0, bound_method: sum of per-box
    shortest paths on the region graph (each action moves one box), proven: true, solver: networkx BFS
    per box, seconds: 0.0003}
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
    position: [0.33, 0.073]
  box_cyan:
    color: cyan
    position: [0.622, 0.263]
  box_magenta:
    color: magenta
    position: [0.561, 0.146]
bowls:
  bowl_green:
    color: green
    center: [0.795, 0.199]
    radius: 0.055
  bowl_cyan:
    color: cyan
    center: [0.108, 0.145]
    radius: 0.055
  bowl_magenta:
    color: magenta
    center: [0.286, 0.192]
    radius: 0.055
box_size: 0.05
border_capacity: 4
