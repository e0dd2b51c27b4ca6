task: shape_formation
id: t7_18
tier: 7
seed: 7700021
reference: {answer: '[{"box": "red_5", "place": [0.6804, 0.3193]}, {"box": "green_5", "place": [1.0177,
    0.1467]}, {"box": "red_3", "place": [0.7716, 0.3571]}, {"box": "yellow_2", "place": [0.8043, 0.616]},
    {"box": "green_6", "place": [0.9363, 0.3353]}, {"box": "green_4", "place": [1.0857, 0.216]}, {"box":
    "blue_4", "place": [0.5047, 0.5655]}, {"box": "blue_2", "place": [0.3345, 0.7047]}, {"box": "blue_1",
    "place": [0.3102, 0.6102]}, {"box": "yellow_3", "place": [0.665, 0.62]}, {"box": "green_2", "place":
    [0.8683, 0.266]}, {"box": "yellow_4", "place": [1.083, 0.608]}, {"box": "blue_6", "place": [0.4351,
    0.6337]}, {"box": "red_1", "place": [0.6679, 0.4786]}, {"box": "green_3", "place": [0.897, 0.1347]},
    {"box": "yellow_1", "place": [0.9437, 0.612]}, {"box": "green_1", "place": [1.057, 0.3473]}, {"box":
    "red_4", "place": [0.7639, 0.4556]}, {"box": "blue_3", "place": [0.3928, 0.5141]}, {"box": "blue_5",
    "place": [0.2986, 0.4876]}, {"box": "red_2", "place": [0.6163, 0.3944]}]', cost: 21.817384, lower_bound: 17.121809,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0665}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.456, 0.514]
  red_2:
    color: red
    position: [0.023, 0.691]
  red_3:
    color: red
    position: [0.938, 0.16]
  red_4:
    color: red
    position: [1.09, 0.404]
  red_5:
    color: red
    position: [0.727, 0.046]
  blue_1:
    color: blue
    position: [0.136, 0.601]
  blue_2:
    color: blue
    position: [0.477, 0.653]
  blue_3:
    color: blue
    position: [0.494, 0.264]
  blue_4:
    color: blue
    position: [1.009, 0.265]
  blue_5:
    color: blue
    position: [0.193, 0.035]
  blue_6:
    color: blue
    position: [0.933, 0.595]
  green_1:
    color: green
    position: [0.788, 0.749]
  green_2:
    color: green
    position: [0.682, 0.498]
  green_3:
    color: green
    position: [0.509, 0.171]
  green_4:
    color: green
    position: [1.111, 0.303]
  green_5:
    color: green
    position: [0.589, 0.223]
  green_6:
    color: green
    position: [0.698, 0.68]
  yellow_1:
    color: yellow
    position: [0.855, 0.224]
  yellow_2:
    color: yellow
    position: [0.789, 0.415]
  yellow_3:
    color: yellow
    position: [0.066, 0.492]
  yellow_4:
    color: yellow
    position: [0.995, 0.486]
bowls:
  bowl_1:
    center: [0.588, 0.581]
    radius: 0.044
  bowl_2:
    center: [0.184, 0.172]
    radius: 0.066
  bowl_3:
    center: [0.175, 0.451]
    radius: 0.063
  bowl_4:
    center: [0.42, 0.081]
    radius: 0.068
shapes:
- type: circle
  color: red
  center: [0.7, 0.401]
  radius: 0.084
- type: polygon
  color: blue
  vertices:
  - [0.521, 0.573]
  - [0.32, 0.715]
  - [0.297, 0.47]
- type: polygon
  color: green
  vertices:
  - [1.054, 0.361]
  - [0.857, 0.318]
  - [0.9, 0.121]
  - [1.097, 0.164]
- type: line
  color: yellow
  start: [0.665, 0.62]
  end: [1.083, 0.608]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
