task: shape_formation
id: t3_14
tier: 3
seed: 7300015
reference: {answer: '[{"box": "blue_3", "place": [0.3322, 0.2863]}, {"box": "blue_2", "place": [0.2113,
    0.137]}, {"box": "blue_4", "place": [0.2175, 0.2556]}, {"box": "red_2", "place": [0.4792, 0.5886]},
    {"box": "red_4", "place": [0.4728, 0.7106]}, {"box": "red_1", "place": [0.5869, 0.7545]}, {"box":
    "red_5", "place": [0.6639, 0.6594]}, {"box": "red_3", "place": [0.5973, 0.5569]}, {"box": "blue_1",
    "place": [0.3221, 0.0944]}, {"box": "blue_5", "place": [0.3969, 0.1867]}]', cost: 11.219727, lower_bound: 7.972655,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0031}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.355, 0.758]
  red_2:
    color: red
    position: [0.133, 0.708]
  red_3:
    color: red
    position: [0.58, 0.448]
  red_4:
    color: red
    position: [0.302, 0.704]
  red_5:
    color: red
    position: [1.035, 0.599]
  blue_1:
    color: blue
    position: [0.887, 0.031]
  blue_2:
    color: blue
    position: [0.232, 0.186]
  blue_3:
    color: blue
    position: [1.144, 0.085]
  blue_4:
    color: blue
    position: [0.074, 0.224]
  blue_5:
    color: blue
    position: [0.556, 0.15]
bowls:
  bowl_1:
    center: [0.709, 0.393]
    radius: 0.062
  bowl_2:
    center: [0.927, 0.451]
    radius: 0.05
  bowl_3:
    center: [0.865, 0.267]
    radius: 0.067
shapes:
- type: circle
  color: red
  center: [0.56, 0.654]
  radius: 0.104
- type: circle
  color: blue
  center: [0.296, 0.192]
  radius: 0.101
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
