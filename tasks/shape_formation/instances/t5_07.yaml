task: shape_formation
id: t5_07
tier: 5
seed: 7500008
reference: {answer: '[{"box": "blue_1", "place": [0.6042, 0.4028]}, {"box": "blue_5", "place": [0.5768,
    0.5142]}, {"box": "green_2", "place": [0.916, 0.51]}, {"box": "red_5", "place": [0.608, 0.1404]},
    {"box": "blue_4", "place": [0.7438, 0.5552]}, {"box": "green_3", "place": [0.9387, 0.3987]}, {"box":
    "green_1", "place": [0.9613, 0.2873]}, {"box": "blue_2", "place": [0.7712, 0.4438]}, {"box": "red_1",
    "place": [0.5428, 0.2253]}, {"box": "blue_3", "place": [0.6535, 0.5625]}, {"box": "red_3", "place":
    [0.442, 0.1895]}, {"box": "green_4", "place": [0.984, 0.176]}, {"box": "red_2", "place": [0.5474,
    0.0522]}, {"box": "blue_6", "place": [0.6945, 0.3955]}, {"box": "red_4", "place": [0.4448, 0.0826]}]',
  cost: 16.395828, lower_bound: 12.670317, bound_method: 'each box off its outline moved once (2 handling
    + distance to its outline band / v_max), plus home to the nearest box and the least start-to-outline
    gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.028}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.915, 0.578]
  red_2:
    color: red
    position: [1.106, 0.054]
  red_3:
    color: red
    position: [0.768, 0.778]
  red_4:
    color: red
    position: [0.745, 0.344]
  red_5:
    color: red
    position: [1.101, 0.542]
  blue_1:
    color: blue
    position: [0.858, 0.049]
  blue_2:
    color: blue
    position: [1.039, 0.077]
  blue_3:
    color: blue
    position: [0.682, 0.469]
  blue_4:
    color: blue
    position: [1.069, 0.204]
  blue_5:
    color: blue
    position: [0.567, 0.474]
  blue_6:
    color: blue
    position: [0.779, 0.227]
  green_1:
    color: green
    position: [1.082, 0.41]
  green_2:
    color: green
    position: [0.714, 0.663]
  green_3:
    color: green
    position: [1.04, 0.464]
  green_4:
    color: green
    position: [0.4, 0.324]
bowls:
  bowl_1:
    center: [0.096, 0.42]
    radius: 0.064
  bowl_2:
    center: [0.371, 0.127]
    radius: 0.046
  bowl_3:
    center: [0.256, 0.625]
    radius: 0.052
shapes:
- type: circle
  color: red
  center: [0.517, 0.138]
  radius: 0.091
- type: polygon
  color: blue
  vertices:
  - [0.57, 0.542]
  - [0.611, 0.375]
  - [0.778, 0.416]
  - [0.737, 0.583]
- type: line
  color: green
  start: [0.984, 0.176]
  end: [0.916, 0.51]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
