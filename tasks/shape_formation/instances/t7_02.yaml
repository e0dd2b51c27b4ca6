task: shape_formation
id: t7_02
tier: 7
seed: 7700004
reference: {answer: '[{"box": "yellow_3", "place": [0.046, 0.212]}, {"box": "red_5", "place": [0.6591,
    0.5572]}, {"box": "blue_6", "place": [0.3663, 0.4096]}, {"box": "green_1", "place": [0.5717, 0.2383]},
    {"box": "green_3", "place": [0.6557, 0.2697]}, {"box": "blue_1", "place": [0.4448, 0.2589]}, {"box":
    "yellow_4", "place": [0.1167, 0.4173]}, {"box": "red_2", "place": [0.7322, 0.4841]}, {"box": "green_2",
    "place": [0.7183, 0.1017]}, {"box": "yellow_2", "place": [0.0813, 0.3147]}, {"box": "blue_5", "place":
    [0.2802, 0.3555]}, {"box": "blue_4", "place": [0.3552, 0.3069]}, {"box": "green_6", "place": [0.519,
    0.123]}, {"box": "green_4", "place": [0.6343, 0.0703]}, {"box": "yellow_1", "place": [0.152, 0.52]},
    {"box": "red_1", "place": [0.706, 0.6494]}, {"box": "red_3", "place": [0.8082, 0.6332]}, {"box": "green_5",
    "place": [0.771, 0.217]}, {"box": "blue_2", "place": [0.4488, 0.3485]}, {"box": "red_4", "place":
    [0.8244, 0.531]}, {"box": "blue_3", "place": [0.4453, 0.4502]}]', cost: 23.914559, lower_bound: 17.897272,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0587}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.188, 0.608]
  red_2:
    color: red
    position: [0.23, 0.127]
  red_3:
    color: red
    position: [0.665, 0.611]
  red_4:
    color: red
    position: [0.955, 0.471]
  red_5:
    color: red
    position: [0.103, 0.198]
  blue_1:
    color: blue
    position: [0.832, 0.253]
  blue_2:
    color: blue
    position: [0.888, 0.346]
  blue_3:
    color: blue
    position: [1.15, 0.754]
  blue_4:
    color: blue
    position: [0.299, 0.206]
  blue_5:
    color: blue
    position: [0.05, 0.262]
  blue_6:
    color: blue
    position: [0.756, 0.518]
  green_1:
    color: green
    position: [0.611, 0.406]
  green_2:
    color: green
    position: [1.088, 0.398]
  green_3:
    color: green
    position: [0.739, 0.368]
  green_4:
    color: green
    position: [0.621, 0.166]
  green_5:
    color: green
    position: [1.116, 0.537]
  green_6:
    color: green
    position: [0.451, 0.089]
  yellow_1:
    color: yellow
    position: [1.109, 0.308]
  yellow_2:
    color: yellow
    position: [1.076, 0.138]
  yellow_3:
    color: yellow
    position: [0.191, 0.049]
  yellow_4:
    color: yellow
    position: [0.485, 0.277]
bowls:
  bowl_1:
    center: [0.333, 0.692]
    radius: 0.063
  bowl_2:
    center: [0.874, 0.448]
    radius: 0.046
  bowl_3:
    center: [0.586, 0.66]
    radius: 0.057
  bowl_4:
    center: [0.937, 0.135]
    radius: 0.06
shapes:
- type: circle
  color: red
  center: [0.746, 0.571]
  radius: 0.088
- type: polygon
  color: blue
  vertices:
  - [0.273, 0.351]
  - [0.452, 0.255]
  - [0.445, 0.459]
- type: polygon
  color: green
  vertices:
  - [0.519, 0.123]
  - [0.692, 0.044]
  - [0.771, 0.217]
  - [0.598, 0.296]
- type: line
  color: yellow
  start: [0.046, 0.212]
  end: [0.152, 0.52]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
