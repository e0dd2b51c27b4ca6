task: shape_formation
id: t7_10
tier: 7
seed: 7700012
reference: {answer: '[{"box": "yellow_4", "place": [0.8587, 0.6543]}, {"box": "green_6", "place": [0.7964,
    0.338]}, {"box": "blue_2", "place": [0.3507, 0.2301]}, {"box": "green_5", "place": [0.6646, 0.2164]},
    {"box": "green_2", "place": [0.7053, 0.3304]}, {"box": "blue_6", "place": [0.2662, 0.1352]}, {"box":
    "blue_4", "place": [0.2259, 0.256]}, {"box": "green_4", "place": [0.8407, 0.1696]}, {"box": "green_1",
    "place": [0.8814, 0.2836]}, {"box": "red_2", "place": [0.6789, 0.4951]}, {"box": "red_5", "place":
    [0.5708, 0.4721]}, {"box": "blue_5", "place": [0.141, 0.1609]}, {"box": "blue_3", "place": [0.101,
    0.282]}, {"box": "red_4", "place": [0.5155, 0.5678]}, {"box": "blue_1", "place": [0.1811, 0.0401]},
    {"box": "green_3", "place": [0.7496, 0.162]}, {"box": "yellow_1", "place": [0.9613, 0.6437]}, {"box":
    "red_1", "place": [0.5895, 0.6499]}, {"box": "yellow_3", "place": [0.756, 0.665]}, {"box": "yellow_2",
    "place": [1.064, 0.633]}, {"box": "red_3", "place": [0.6904, 0.605]}]', cost: 22.608652, lower_bound: 16.565117,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0475}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.01, 0.727]
  red_2:
    color: red
    position: [1.155, 0.088]
  red_3:
    color: red
    position: [1.017, 0.635]
  red_4:
    color: red
    position: [0.074, 0.697]
  red_5:
    color: red
    position: [0.426, 0.493]
  blue_1:
    color: blue
    position: [0.42, 0.774]
  blue_2:
    color: blue
    position: [0.52, 0.609]
  blue_3:
    color: blue
    position: [0.065, 0.386]
  blue_4:
    color: blue
    position: [0.254, 0.382]
  blue_5:
    color: blue
    position: [0.255, 0.505]
  blue_6:
    color: blue
    position: [0.746, 0.368]
  green_1:
    color: green
    position: [1.004, 0.264]
  green_2:
    color: green
    position: [0.661, 0.375]
  green_3:
    color: green
    position: [0.457, 0.022]
  green_4:
    color: green
    position: [0.437, 0.429]
  green_5:
    color: green
    position: [0.329, 0.349]
  green_6:
    color: green
    position: [0.723, 0.664]
  yellow_1:
    color: yellow
    position: [0.649, 0.45]
  yellow_2:
    color: yellow
    position: [1.056, 0.757]
  yellow_3:
    color: yellow
    position: [0.655, 0.541]
  yellow_4:
    color: yellow
    position: [0.401, 0.308]
bowls:
  bowl_1:
    center: [0.97, 0.39]
    radius: 0.065
  bowl_2:
    center: [0.968, 0.134]
    radius: 0.054
  bowl_3:
    center: [0.445, 0.124]
    radius: 0.065
  bowl_4:
    center: [1.127, 0.185]
    radius: 0.056
shapes:
- type: circle
  color: red
  center: [0.609, 0.558]
  radius: 0.094
- type: polygon
  color: blue
  vertices:
  - [0.101, 0.282]
  - [0.181, 0.04]
  - [0.351, 0.23]
- type: polygon
  color: green
  vertices:
  - [0.889, 0.305]
  - [0.718, 0.366]
  - [0.657, 0.195]
  - [0.828, 0.134]
- type: line
  color: yellow
  start: [1.064, 0.633]
  end: [0.756, 0.665]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
