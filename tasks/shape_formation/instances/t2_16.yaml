task: shape_formation
id: t2_16
tier: 2
seed: 7200017
reference: {answer: '[{"box": "blue_3", "place": [0.7332598846298224, 0.10925988462982239]}, {"box": "blue_1",
    "place": [0.7332598846298224, 0.21674011537017762]}, {"box": "red_4", "place": [0.883155451968177,
    0.3538647980218781]}, {"box": "red_1", "place": [0.919864798021878, 0.4668445480318229]}, {"box":
    "red_3", "place": [1.032844548031823, 0.43013520197812194]}, {"box": "blue_2", "place": [0.8407401153701777,
    0.21674011537017762]}, {"box": "red_2", "place": [0.9961352019781219, 0.31715545196817707]}, {"box":
    "blue_4", "place": [0.8407401153701777, 0.10925988462982239]}]', cost: 9.922616, lower_bound: 9.922616,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 118 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3845}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.704, 0.693]
  red_2:
    color: red
    position: [0.8, 0.191]
  red_3:
    color: red
    position: [0.802, 0.778]
  red_4:
    color: red
    position: [0.364, 0.623]
  blue_1:
    color: blue
    position: [0.404, 0.483]
  blue_2:
    color: blue
    position: [0.901, 0.764]
  blue_3:
    color: blue
    position: [0.304, 0.027]
  blue_4:
    color: blue
    position: [1.14, 0.289]
bowls:
  bowl_1:
    center: [0.437, 0.733]
    radius: 0.051
  bowl_2:
    center: [0.372, 0.232]
    radius: 0.051
shapes:
- type: circle
  color: red
  center: [0.958, 0.392]
  radius: 0.084
- type: circle
  color: blue
  center: [0.787, 0.163]
  radius: 0.076
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.832, 1.168]
