task: shape_formation
id: t6_01
tier: 6
seed: 7600002
reference: {answer: '[{"box": "green_5", "place": [0.5415, 0.4125]}, {"box": "blue_1", "place": [0.9858,
    0.2764]}, {"box": "green_4", "place": [0.6452, 0.5702]}, {"box": "red_1", "place": [0.4304, 0.2558]},
    {"box": "blue_4", "place": [0.887, 0.3519]}, {"box": "green_6", "place": [0.6228, 0.4782]}, {"box":
    "blue_2", "place": [0.7853, 0.3165]}, {"box": "red_2", "place": [0.5513, 0.1215]}, {"box": "blue_6",
    "place": [0.8713, 0.2286]}, {"box": "green_2", "place": [0.5465, 0.6475]}, {"box": "blue_5", "place":
    [1.0061, 0.3825]}, {"box": "red_5", "place": [0.5396, 0.2326]}, {"box": "red_4", "place": [0.4492,
    0.0761]}, {"box": "green_1", "place": [0.4428, 0.4898]}, {"box": "green_3", "place": [0.4652, 0.5818]},
    {"box": "red_3", "place": [0.3745, 0.1591]}, {"box": "blue_3", "place": [0.9528, 0.158]}]', cost: 19.660729,
  lower_bound: 14.491587, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0175}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.59, 0.626]
  red_2:
    color: red
    position: [0.798, 0.358]
  red_3:
    color: red
    position: [0.141, 0.34]
  red_4:
    color: red
    position: [0.621, 0.228]
  red_5:
    color: red
    position: [1.169, 0.699]
  blue_1:
    color: blue
    position: [0.311, 0.332]
  blue_2:
    color: blue
    position: [0.545, 0.351]
  blue_3:
    color: blue
    position: [0.023, 0.192]
  blue_4:
    color: blue
    position: [0.403, 0.386]
  blue_5:
    color: blue
    position: [0.71, 0.729]
  blue_6:
    color: blue
    position: [0.738, 0.234]
  green_1:
    color: green
    position: [0.177, 0.187]
  green_2:
    color: green
    position: [1.034, 0.631]
  green_3:
    color: green
    position: [0.211, 0.609]
  green_4:
    color: green
    position: [0.888, 0.419]
  green_5:
    color: green
    position: [0.101, 0.112]
  green_6:
    color: green
    position: [0.684, 0.479]
bowls:
  bowl_1:
    center: [0.731, 0.577]
    radius: 0.06
  bowl_2:
    center: [0.14, 0.461]
    radius: 0.069
  bowl_3:
    center: [0.913, 0.521]
    radius: 0.062
  bowl_4:
    center: [1.09, 0.201]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.469, 0.169]
  radius: 0.095
- type: polygon
  color: blue
  vertices:
  - [1.016, 0.385]
  - [0.778, 0.324]
  - [0.95, 0.148]
- type: polygon
  color: green
  vertices:
  - [0.412, 0.514]
  - [0.56, 0.398]
  - [0.676, 0.546]
  - [0.528, 0.662]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
