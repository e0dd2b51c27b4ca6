task: shape_formation
id: t4_01
tier: 4
seed: 7400002
reference: {answer: '[{"box": "blue_2", "place": [0.7, 0.4496]}, {"box": "red_2", "place": [0.1108, 0.3096]},
    {"box": "blue_5", "place": [0.5859, 0.55]}, {"box": "red_3", "place": [0.0828, 0.193]}, {"box": "blue_3",
    "place": [0.6096, 0.499]}, {"box": "blue_1", "place": [0.7299, 0.5984]}, {"box": "blue_6", "place":
    [0.674, 0.6035]}, {"box": "red_4", "place": [0.2762, 0.2082]}, {"box": "red_1", "place": [0.2303,
    0.319]}, {"box": "blue_4", "place": [0.7324, 0.4953]}, {"box": "red_5", "place": [0.185, 0.1303]}]',
  cost: 13.523391, lower_bound: 10.082892, bound_method: 'each box off its outline moved once (2 handling
    + distance to its outline band / v_max), plus home to the nearest box and the least start-to-outline
    gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.1143}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.428, 0.479]
  red_2:
    color: red
    position: [0.485, 0.56]
  red_3:
    color: red
    position: [0.629, 0.55]
  red_4:
    color: red
    position: [1.095, 0.449]
  red_5:
    color: red
    position: [1.101, 0.222]
  blue_1:
    color: blue
    position: [0.802, 0.599]
  blue_2:
    color: blue
    position: [0.8, 0.046]
  blue_3:
    color: blue
    position: [0.175, 0.215]
  blue_4:
    color: blue
    position: [0.829, 0.306]
  blue_5:
    color: blue
    position: [0.158, 0.324]
  blue_6:
    color: blue
    position: [0.921, 0.741]
bowls:
  bowl_1:
    center: [1.0, 0.43]
    radius: 0.049
  bowl_2:
    center: [0.445, 0.711]
    radius: 0.065
  bowl_3:
    center: [0.981, 0.141]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [0.177, 0.232]
  radius: 0.102
- type: polygon
  color: blue
  vertices:
  - [0.729, 0.637]
  - [0.553, 0.53]
  - [0.734, 0.431]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
