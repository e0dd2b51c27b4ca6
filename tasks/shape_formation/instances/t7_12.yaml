task: shape_formation
id: t7_12
tier: 7
seed: 7700014
reference: {answer: '[{"box": "yellow_3", "place": [0.1747, 0.1063]}, {"box": "red_1", "place": [0.3467,
    0.4706]}, {"box": "green_5", "place": [0.5002, 0.3829]}, {"box": "blue_6", "place": [0.9957, 0.634]},
    {"box": "green_6", "place": [0.6382, 0.5285]}, {"box": "green_3", "place": [0.7278, 0.4711]}, {"box":
    "green_4", "place": [0.7031, 0.3345]}, {"box": "yellow_4", "place": [0.38, 0.041]}, {"box": "blue_2",
    "place": [0.9978, 0.5305]}, {"box": "red_3", "place": [0.351, 0.636]}, {"box": "green_1", "place":
    [0.5249, 0.5195]}, {"box": "red_5", "place": [0.409, 0.5517]}, {"box": "red_2", "place": [0.2503,
    0.5047]}, {"box": "red_4", "place": [0.253, 0.607]}, {"box": "yellow_2", "place": [0.072, 0.139]},
    {"box": "blue_4", "place": [0.9168, 0.5686]}, {"box": "blue_5", "place": [1.0864, 0.5845]}, {"box":
    "blue_3", "place": [1.0694, 0.6856]}, {"box": "blue_1", "place": [1.0939, 0.495]}, {"box": "green_2",
    "place": [0.5898, 0.3255]}, {"box": "yellow_1", "place": [0.2773, 0.0737]}]', cost: 21.468701, lower_bound: 16.540644,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0465}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.262, 0.086]
  red_2:
    color: red
    position: [0.21, 0.5]
  red_3:
    color: red
    position: [0.993, 0.467]
  red_4:
    color: red
    position: [0.12, 0.53]
  red_5:
    color: red
    position: [0.415, 0.485]
  blue_1:
    color: blue
    position: [1.088, 0.377]
  blue_2:
    color: blue
    position: [0.485, 0.157]
  blue_3:
    color: blue
    position: [0.99, 0.772]
  blue_4:
    color: blue
    position: [0.134, 0.025]
  blue_5:
    color: blue
    position: [0.936, 0.442]
  blue_6:
    color: blue
    position: [0.752, 0.569]
  green_1:
    color: green
    position: [0.467, 0.774]
  green_2:
    color: green
    position: [1.038, 0.527]
  green_3:
    color: green
    position: [0.849, 0.527]
  green_4:
    color: green
    position: [0.844, 0.411]
  green_5:
    color: green
    position: [0.496, 0.424]
  green_6:
    color: green
    position: [1.034, 0.708]
  yellow_1:
    color: yellow
    position: [0.791, 0.06]
  yellow_2:
    color: yellow
    position: [0.071, 0.581]
  yellow_3:
    color: yellow
    position: [0.685, 0.118]
  yellow_4:
    color: yellow
    position: [0.992, 0.024]
bowls:
  bowl_1:
    center: [0.309, 0.363]
    radius: 0.044
  bowl_2:
    center: [1.048, 0.109]
    radius: 0.041
  bowl_3:
    center: [0.529, 0.705]
    radius: 0.054
  bowl_4:
    center: [0.999, 0.371]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.322, 0.554]
  radius: 0.087
- type: polygon
  color: blue
  vertices:
  - [1.068, 0.694]
  - [0.91, 0.563]
  - [1.102, 0.492]
- type: polygon
  color: green
  vertices:
  - [0.493, 0.343]
  - [0.698, 0.306]
  - [0.735, 0.511]
  - [0.53, 0.548]
- type: line
  color: yellow
  start: [0.38, 0.041]
  end: [0.072, 0.139]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
