task: shape_formation
id: t5_00
tier: 5
seed: 7500001
reference: {answer: '[{"box": "green_4", "place": [0.6177, 0.376]}, {"box": "blue_1", "place": [0.6517,
    0.537]}, {"box": "blue_4", "place": [0.741, 0.5303]}, {"box": "red_4", "place": [1.1059, 0.4065]},
    {"box": "green_1", "place": [0.717, 0.396]}, {"box": "green_3", "place": [0.5183, 0.356]}, {"box":
    "blue_5", "place": [0.665, 0.7157]}, {"box": "red_2", "place": [0.9194, 0.3349]}, {"box": "red_1",
    "place": [1.0386, 0.303]}, {"box": "red_3", "place": [1.0282, 0.5024]}, {"box": "blue_6", "place":
    [0.837, 0.613]}, {"box": "blue_2", "place": [0.7543, 0.709]}, {"box": "green_2", "place": [0.419,
    0.336]}, {"box": "blue_3", "place": [0.569, 0.633]}, {"box": "red_5", "place": [0.9129, 0.4582]}]',
  cost: 17.061905, lower_bound: 12.438295, bound_method: 'each box off its outline moved once (2 handling
    + distance to its outline band / v_max), plus home to the nearest box and the least start-to-outline
    gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0248}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.072, 0.238]
  red_2:
    color: red
    position: [0.1, 0.693]
  red_3:
    color: red
    position: [1.004, 0.57]
  red_4:
    color: red
    position: [0.605, 0.7]
  red_5:
    color: red
    position: [0.446, 0.611]
  blue_1:
    color: blue
    position: [0.72, 0.21]
  blue_2:
    color: blue
    position: [0.873, 0.685]
  blue_3:
    color: blue
    position: [0.135, 0.464]
  blue_4:
    color: blue
    position: [0.741, 0.509]
  blue_5:
    color: blue
    position: [0.118, 0.509]
  blue_6:
    color: blue
    position: [0.987, 0.502]
  green_1:
    color: green
    position: [1.176, 0.599]
  green_2:
    color: green
    position: [0.035, 0.706]
  green_3:
    color: green
    position: [0.414, 0.023]
  green_4:
    color: green
    position: [0.504, 0.086]
bowls:
  bowl_1:
    center: [0.959, 0.156]
    radius: 0.057
  bowl_2:
    center: [0.193, 0.141]
    radius: 0.059
  bowl_3:
    center: [1.121, 0.105]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [1.001, 0.401]
  radius: 0.105
- type: polygon
  color: blue
  vertices:
  - [0.713, 0.757]
  - [0.569, 0.633]
  - [0.693, 0.489]
  - [0.837, 0.613]
- type: line
  color: green
  start: [0.419, 0.336]
  end: [0.717, 0.396]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
