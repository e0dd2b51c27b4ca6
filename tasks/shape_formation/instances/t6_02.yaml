task: shape_formation
id: t6_02
tier: 6
seed: 7600003
reference: {answer: '[{"box": "blue_2", "place": [0.7749, 0.5337]}, {"box": "blue_6", "place": [0.8615,
    0.6899]}, {"box": "green_3", "place": [0.5744, 0.2809]}, {"box": "green_6", "place": [0.4844, 0.2624]},
    {"box": "red_3", "place": [1.0909, 0.0624]}, {"box": "blue_1", "place": [0.8369, 0.5186]}, {"box":
    "red_1", "place": [1.1113, 0.217]}, {"box": "green_5", "place": [0.6284, 0.1803]}, {"box": "green_2",
    "place": [0.5696, 0.1136]}, {"box": "green_1", "place": [0.4796, 0.0951]}, {"box": "green_4", "place":
    [0.4256, 0.1957]}, {"box": "red_4", "place": [1.0039, 0.1039]}, {"box": "blue_5", "place": [0.8788,
    0.6284]}, {"box": "blue_4", "place": [0.7455, 0.6709]}, {"box": "blue_3", "place": [0.7008, 0.6248]},
    {"box": "red_5", "place": [1.0165, 0.1994]}, {"box": "red_2", "place": [1.1573, 0.1323]}]', cost: 18.891317,
  lower_bound: 15.12005, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0385}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.006, 0.659]
  red_2:
    color: red
    position: [1.112, 0.624]
  red_3:
    color: red
    position: [0.282, 0.214]
  red_4:
    color: red
    position: [0.177, 0.255]
  red_5:
    color: red
    position: [0.678, 0.554]
  blue_1:
    color: blue
    position: [0.943, 0.351]
  blue_2:
    color: blue
    position: [0.543, 0.232]
  blue_3:
    color: blue
    position: [0.201, 0.481]
  blue_4:
    color: blue
    position: [0.624, 0.771]
  blue_5:
    color: blue
    position: [1.058, 0.162]
  blue_6:
    color: blue
    position: [0.777, 0.612]
  green_1:
    color: green
    position: [0.346, 0.055]
  green_2:
    color: green
    position: [0.486, 0.2]
  green_3:
    color: green
    position: [0.728, 0.757]
  green_4:
    color: green
    position: [0.28, 0.114]
  green_5:
    color: green
    position: [1.027, 0.466]
  green_6:
    color: green
    position: [0.476, 0.364]
bowls:
  bowl_1:
    center: [1.115, 0.344]
    radius: 0.061
  bowl_2:
    center: [0.303, 0.702]
    radius: 0.05
  bowl_3:
    center: [0.701, 0.275]
    radius: 0.06
  bowl_4:
    center: [0.34, 0.441]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [1.076, 0.143]
  radius: 0.082
- type: polygon
  color: blue
  vertices:
  - [0.905, 0.697]
  - [0.673, 0.659]
  - [0.821, 0.477]
- type: polygon
  color: green
  vertices:
  - [0.411, 0.223]
  - [0.492, 0.072]
  - [0.643, 0.153]
  - [0.562, 0.304]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
