task: shape_formation
id: t2_03
tier: 2
seed: 7200004
reference: {answer: '[{"box": "blue_2", "place": [0.2085, 0.1074]}, {"box": "red_3", "place": [0.386,
    0.4762]}, {"box": "red_1", "place": [0.4678, 0.548]}, {"box": "blue_3", "place": [0.1415, 0.2326]},
    {"box": "red_2", "place": [0.3142, 0.558]}, {"box": "red_4", "place": [0.396, 0.6298]}, {"box": "blue_4",
    "place": [0.2376, 0.2035]}, {"box": "blue_1", "place": [0.1124, 0.1365]}]', cost: 8.628838, lower_bound: 6.818114,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0158}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.687, 0.305]
  red_2:
    color: red
    position: [0.058, 0.49]
  red_3:
    color: red
    position: [0.494, 0.076]
  red_4:
    color: red
    position: [0.398, 0.745]
  blue_1:
    color: blue
    position: [0.072, 0.164]
  blue_2:
    color: blue
    position: [0.654, 0.219]
  blue_3:
    color: blue
    position: [0.382, 0.564]
  blue_4:
    color: blue
    position: [0.648, 0.777]
bowls:
  bowl_1:
    center: [0.578, 0.123]
    radius: 0.054
  bowl_2:
    center: [1.131, 0.494]
    radius: 0.068
shapes:
- type: circle
  color: red
  center: [0.391, 0.553]
  radius: 0.077
- type: circle
  color: blue
  center: [0.175, 0.17]
  radius: 0.071
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
