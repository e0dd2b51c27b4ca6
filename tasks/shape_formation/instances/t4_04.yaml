task: shape_formation
id: t4_04
tier: 4
seed: 7400005
reference: {answer: '[{"box": "red_4", "place": [0.594, 0.4704]}, {"box": "red_1", "place": [0.6942, 0.4836]},
    {"box": "red_5", "place": [0.7126, 0.583]}, {"box": "blue_3", "place": [0.1903, 0.4968]}, {"box":
    "red_3", "place": [0.5504, 0.5617]}, {"box": "blue_4", "place": [0.2176, 0.601]}, {"box": "red_2",
    "place": [0.6238, 0.6313]}, {"box": "blue_2", "place": [0.2927, 0.5293]}, {"box": "blue_1", "place":
    [0.0905, 0.4672]}, {"box": "blue_6", "place": [0.114, 0.572]}, {"box": "blue_5", "place": [0.1384,
    0.6737]}]', cost: 14.567385, lower_bound: 10.36061, bound_method: 'each box off its outline moved
    once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the least
    start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.016}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.722, 0.125]
  red_2:
    color: red
    position: [0.558, 0.108]
  red_3:
    color: red
    position: [0.347, 0.246]
  red_4:
    color: red
    position: [0.541, 0.043]
  red_5:
    color: red
    position: [1.168, 0.145]
  blue_1:
    color: blue
    position: [0.894, 0.036]
  blue_2:
    color: blue
    position: [0.839, 0.409]
  blue_3:
    color: blue
    position: [1.121, 0.331]
  blue_4:
    color: blue
    position: [0.515, 0.687]
  blue_5:
    color: blue
    position: [0.093, 0.749]
  blue_6:
    color: blue
    position: [0.144, 0.532]
bowls:
  bowl_1:
    center: [0.95, 0.292]
    radius: 0.048
  bowl_2:
    center: [0.895, 0.577]
    radius: 0.055
  bowl_3:
    center: [0.858, 0.156]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.635, 0.546]
  radius: 0.086
- type: polygon
  color: blue
  vertices:
  - [0.09, 0.465]
  - [0.295, 0.53]
  - [0.137, 0.675]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
