task: shape_formation
id: t7_16
tier: 7
seed: 7700018
reference: {answer: '[{"box": "blue_5", "place": [0.4791, 0.0489]}, {"box": "blue_1", "place": [0.4239,
    0.2233]}, {"box": "yellow_4", "place": [1.0697, 0.6517]}, {"box": "red_4", "place": [0.9245, 0.1347]},
    {"box": "green_1", "place": [0.4499, 0.4417]}, {"box": "red_3", "place": [0.7701, 0.1675]}, {"box":
    "yellow_1", "place": [1.0143, 0.5623]}, {"box": "blue_3", "place": [0.4929, 0.1144]}, {"box": "blue_4",
    "place": [0.3502, 0.0439]}, {"box": "blue_6", "place": [0.3, 0.0886]}, {"box": "yellow_2", "place":
    [0.959, 0.473]}, {"box": "red_2", "place": [0.8593, 0.2072]}, {"box": "green_2", "place": [0.5159,
    0.4982]}, {"box": "green_4", "place": [0.3921, 0.6163]}, {"box": "green_5", "place": [0.3261, 0.5598]},
    {"box": "green_6", "place": [0.3414, 0.4404]}, {"box": "yellow_3", "place": [1.125, 0.741]}, {"box":
    "green_3", "place": [0.5006, 0.6176]}, {"box": "blue_2", "place": [0.3601, 0.2027]}, {"box": "red_5",
    "place": [0.7803, 0.0705]}, {"box": "red_1", "place": [0.8758, 0.0502]}]', cost: 23.074665, lower_bound: 17.146084,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0727}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.842, 0.068]
  red_2:
    color: red
    position: [0.918, 0.59]
  red_3:
    color: red
    position: [0.41, 0.615]
  red_4:
    color: red
    position: [1.064, 0.587]
  red_5:
    color: red
    position: [0.038, 0.572]
  blue_1:
    color: blue
    position: [0.46, 0.215]
  blue_2:
    color: blue
    position: [0.598, 0.508]
  blue_3:
    color: blue
    position: [1.084, 0.512]
  blue_4:
    color: blue
    position: [0.387, 0.129]
  blue_5:
    color: blue
    position: [0.613, 0.047]
  blue_6:
    color: blue
    position: [0.062, 0.156]
  green_1:
    color: green
    position: [0.594, 0.277]
  green_2:
    color: green
    position: [0.895, 0.093]
  green_3:
    color: green
    position: [0.655, 0.574]
  green_4:
    color: green
    position: [0.352, 0.602]
  green_5:
    color: green
    position: [0.155, 0.609]
  green_6:
    color: green
    position: [0.067, 0.518]
  yellow_1:
    color: yellow
    position: [0.929, 0.526]
  yellow_2:
    color: yellow
    position: [0.107, 0.155]
  yellow_3:
    color: yellow
    position: [0.124, 0.467]
  yellow_4:
    color: yellow
    position: [0.429, 0.367]
bowls:
  bowl_1:
    center: [0.391, 0.297]
    radius: 0.048
  bowl_2:
    center: [1.008, 0.142]
    radius: 0.058
  bowl_3:
    center: [0.237, 0.554]
    radius: 0.055
  bowl_4:
    center: [1.139, 0.276]
    radius: 0.058
shapes:
- type: circle
  color: red
  center: [0.842, 0.126]
  radius: 0.083
- type: polygon
  color: blue
  vertices:
  - [0.275, 0.041]
  - [0.533, 0.051]
  - [0.395, 0.269]
- type: polygon
  color: green
  vertices:
  - [0.32, 0.607]
  - [0.343, 0.428]
  - [0.522, 0.451]
  - [0.499, 0.63]
- type: line
  color: yellow
  start: [1.125, 0.741]
  end: [0.959, 0.473]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
