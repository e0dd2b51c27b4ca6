task: shape_formation
id: t6_18
tier: 6
seed: 7600019
reference: {answer: '[{"box": "green_5", "place": [1.046, 0.46]}, {"box": "blue_5", "place": [1.069, 0.256]},
    {"box": "green_1", "place": [1.094, 0.54]}, {"box": "green_3", "place": [1.078, 0.652]}, {"box": "red_3",
    "place": [0.4346, 0.3062]}, {"box": "blue_1", "place": [0.8641, 0.0781]}, {"box": "red_4", "place":
    [0.4295, 0.2088]}, {"box": "green_6", "place": [0.902, 0.572]}, {"box": "blue_2", "place": [0.8122,
    0.3439]}, {"box": "red_1", "place": [0.2821, 0.2653]}, {"box": "red_5", "place": [0.3353, 0.1835]},
    {"box": "green_2", "place": [0.95, 0.652]}, {"box": "blue_4", "place": [0.9406, 0.3]}, {"box": "red_2",
    "place": [0.3435, 0.3412]}, {"box": "blue_6", "place": [0.838, 0.2111]}, {"box": "green_4", "place":
    [0.918, 0.46]}, {"box": "blue_3", "place": [0.9665, 0.167]}]', cost: 21.921866, lower_bound: 15.16671,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0401}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.124, 0.52]
  red_2:
    color: red
    position: [0.207, 0.731]
  red_3:
    color: red
    position: [0.303, 0.719]
  red_4:
    color: red
    position: [0.515, 0.209]
  red_5:
    color: red
    position: [0.022, 0.195]
  blue_1:
    color: blue
    position: [0.279, 0.248]
  blue_2:
    color: blue
    position: [0.524, 0.67]
  blue_3:
    color: blue
    position: [0.493, 0.584]
  blue_4:
    color: blue
    position: [0.489, 0.759]
  blue_5:
    color: blue
    position: [0.953, 0.546]
  blue_6:
    color: blue
    position: [0.191, 0.476]
  green_1:
    color: green
    position: [1.089, 0.144]
  green_2:
    color: green
    position: [0.186, 0.21]
  green_3:
    color: green
    position: [1.119, 0.625]
  green_4:
    color: green
    position: [0.561, 0.257]
  green_5:
    color: green
    position: [0.54, 0.155]
  green_6:
    color: green
    position: [0.417, 0.265]
bowls:
  bowl_1:
    center: [0.684, 0.434]
    radius: 0.065
  bowl_2:
    center: [0.186, 0.361]
    radius: 0.041
  bowl_3:
    center: [1.121, 0.443]
    radius: 0.05
  bowl_4:
    center: [0.407, 0.081]
    radius: 0.068
shapes:
- type: circle
  color: red
  center: [0.365, 0.261]
  radius: 0.083
- type: polygon
  color: blue
  vertices:
  - [1.069, 0.256]
  - [0.812, 0.344]
  - [0.864, 0.078]
- type: polygon
  color: green
  vertices:
  - [0.902, 0.46]
  - [1.094, 0.46]
  - [1.094, 0.652]
  - [0.902, 0.652]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
