task: boxnet3d
id: t2_16
tier: 2
seed: 208317
reference: {answer: 'pick_place(arm_2, box_blue, bowl_blue)

    pick_place(arm_2, box_magenta, border_2_3)

    pick_place(arm_3, box_magenta, bowl_magenta)

    pick_place(arm_2, box_red, border_2_3)

    pick_place(arm_3, box_red, bowl_red)

    pick_place(arm_3, box_yellow, border_2_3)

    pick_place(arm_2, box_yellow, border_1_2)

    pick_place(arm_1, box_yellow, bowl_yellow)', cost: 8.0, lower_bound: 8.0, bound_method: sum of per-box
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
    position: [0.786, 0.047]
  box_yellow:
    color: yellow
    position: [1.222, 0.072]
  box_blue:
    color: blue
    position: [0.903, 0.17]
  box_magenta:
    color: magenta
    position: [0.612, 0.034]
bowls:
  bowl_red:
    color: red
    center: [1.183, 0.207]
    radius: 0.055
  bowl_yellow:
    color: yellow
    center: [0.15, 0.102]
    radius: 0.055
  bowl_blue:
    color: blue
    center: [0.689, 0.153]
    radius: 0.055
  bowl_magenta:
    color: magenta
    center: [1.111, 0.035]
    radius: 0.055
box_size: 0.05
border_capacity: 4
