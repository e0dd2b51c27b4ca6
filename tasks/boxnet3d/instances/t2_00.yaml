task: boxnet3d
id: t2_00
tier: 2
seed: 208301
reference: {answer: 'pick_place(arm_1, box_green, bowl_green)

    pick_place(arm_2, box_yellow, border_2_3)

    pick_place(arm_3, box_yellow, bowl_yellow)

    pick_place(arm_2, box_blue, bowl_blue)

    pick_place(arm_1, box_red, border_1_2)

    pick_place(arm_2, box_red, bowl_red)', cost: 6.0, lower_bound: 6.0, bound_method: sum of per-box shortest
    paths on the region graph (each action moves one box), proven: true, solver: networkx BFS per box,
  seconds: 0.0003}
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
    position: [0.073, 0.033]
  box_yellow:
    color: yellow
    position: [0.453, 0.255]
  box_green:
    color: green
    position: [0.448, 0.085]
  box_blue:
    color: blue
    position: [0.666, 0.101]
bowls:
  bowl_red:
    color: red
    center: [0.687, 0.209]
    radius: 0.055
  bowl_yellow:
    color: yellow
    center: [1.24, 0.153]
    radius: 0.055
  bowl_green:
    color: green
    center: [0.213, 0.043]
    radius: 0.055
  bowl_blue:
    color: blue
    center: [0.769, 0.07]
    radius: 0.055
box_size: 0.05
border_capacity: 4
