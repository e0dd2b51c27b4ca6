task: shape_formation
id: t7_08
tier: 7
seed: 7700010
reference: {answer: '[{"box": "green_2", "place": [0.6812, 0.17]}, {"box": "red_5", "place": [0.8412,
    0.5682]}, {"box": "blue_3", "place": [0.3234, 0.551]}, {"box": "red_4", "place": [0.7018, 0.7005]},
    {"box": "red_2", "place": [0.8062, 0.7571]}, {"box": "green_6", "place": [0.7068, 0.416]}, {"box":
    "blue_1", "place": [0.202, 0.5151]}, {"box": "green_5", "place": [0.5881, 0.3507]}, {"box": "green_3",
    "place": [0.6036, 0.2465]}, {"box": "yellow_2", "place": [1.046, 0.289]}, {"box": "green_4", "place":
    [0.7999, 0.2353]}, {"box": "blue_6", "place": [0.2989, 0.4132]}, {"box": "blue_2", "place": [0.1622,
    0.3797]}, {"box": "red_3", "place": [0.7235, 0.5837]}, {"box": "yellow_4", "place": [0.984, 0.405]},
    {"box": "yellow_1", "place": [1.108, 0.173]}, {"box": "green_1", "place": [0.7844, 0.3395]}, {"box":
    "blue_5", "place": [0.2693, 0.2896]}, {"box": "blue_4", "place": [0.0705, 0.4671]}, {"box": "yellow_3",
    "place": [0.922, 0.521]}, {"box": "red_1", "place": [0.8923, 0.6754]}]', cost: 22.603905, lower_bound: 17.639636,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0355}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.027, 0.625]
  red_2:
    color: red
    position: [0.404, 0.507]
  red_3:
    color: red
    position: [0.132, 0.339]
  red_4:
    color: red
    position: [0.232, 0.43]
  red_5:
    color: red
    position: [0.708, 0.051]
  blue_1:
    color: blue
    position: [0.8, 0.299]
  blue_2:
    color: blue
    position: [0.21, 0.302]
  blue_3:
    color: blue
    position: [0.923, 0.587]
  blue_4:
    color: blue
    position: [0.125, 0.283]
  blue_5:
    color: blue
    position: [0.276, 0.267]
  blue_6:
    color: blue
    position: [0.641, 0.117]
  green_1:
    color: green
    position: [1.17, 0.187]
  green_2:
    color: green
    position: [0.413, 0.031]
  green_3:
    color: green
    position: [0.268, 0.219]
  green_4:
    color: green
    position: [1.053, 0.172]
  green_5:
    color: green
    position: [0.165, 0.47]
  green_6:
    color: green
    position: [0.481, 0.539]
  yellow_1:
    color: yellow
    position: [1.049, 0.103]
  yellow_2:
    color: yellow
    position: [0.548, 0.262]
  yellow_3:
    color: yellow
    position: [0.028, 0.724]
  yellow_4:
    color: yellow
    position: [0.706, 0.466]
bowls:
  bowl_1:
    center: [0.968, 0.724]
    radius: 0.054
  bowl_2:
    center: [1.119, 0.495]
    radius: 0.067
  bowl_3:
    center: [0.322, 0.681]
    radius: 0.063
  bowl_4:
    center: [0.592, 0.66]
    radius: 0.054
shapes:
- type: circle
  color: red
  center: [0.793, 0.657]
  radius: 0.101
- type: polygon
  color: blue
  vertices:
  - [0.276, 0.284]
  - [0.325, 0.56]
  - [0.062, 0.464]
- type: polygon
  color: green
  vertices:
  - [0.654, 0.155]
  - [0.832, 0.253]
  - [0.734, 0.431]
  - [0.556, 0.333]
- type: line
  color: yellow
  start: [0.922, 0.521]
  end: [1.108, 0.173]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
