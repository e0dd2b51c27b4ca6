task: shape_formation
id: t1_02
tier: 1
seed: 7100003
reference: {answer: '[{"box": "red_2", "place": [0.8218521636184685, 0.6494113104713564]}, {"box": "red_1",
    "place": [0.9206888560440283, 0.6815252985509344]}, {"box": "blue_1", "place": [0.1365, 0.30563655198428696]},
    {"box": "red_3", "place": [0.8434589803375032, 0.7510633909777091]}, {"box": "blue_3", "place": [0.13649999999999998,
    0.404363448015713]}, {"box": "blue_2", "place": [0.051, 0.355]}]', cost: 8.69808, lower_bound: 8.69808,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 56 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.6585}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.168, 0.167]
  red_2:
    color: red
    position: [0.77, 0.096]
  red_3:
    color: red
    position: [0.42, 0.297]
  blue_1:
    color: blue
    position: [1.037, 0.371]
  blue_2:
    color: blue
    position: [0.39, 0.598]
  blue_3:
    color: blue
    position: [0.908, 0.742]
bowls:
  bowl_1:
    center: [0.592, 0.213]
    radius: 0.055
shapes:
- type: circle
  color: red
  center: [0.862, 0.694]
  radius: 0.06
- type: circle
  color: blue
  center: [0.108, 0.355]
  radius: 0.057
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.832, 1.168]
