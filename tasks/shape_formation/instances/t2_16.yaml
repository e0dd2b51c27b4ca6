task: shape_formation
id: t2_16
tier: 2
seed: 7200017
reference: {answer: '[{"box": "blue_3", "place": [0.7534, 0.0948]}, {"box": "blue_1", "place": [0.7188,
    0.1966]}, {"box": "red_4", "place": [0.8756, 0.3756]}, {"box": "red_1", "place": [0.9416, 0.4744]},
    {"box": "red_3", "place": [1.0404, 0.4084]}, {"box": "blue_2", "place": [0.8206, 0.2312]}, {"box":
    "red_2", "place": [0.9744, 0.3096]}, {"box": "blue_4", "place": [0.8552, 0.1294]}]', cost: 9.950427,
  lower_bound: 7.493039, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0022}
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
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
