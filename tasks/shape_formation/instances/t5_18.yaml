task: shape_formation
id: t5_18
tier: 5
seed: 7500019
reference: {answer: '[{"box": "green_1", "place": [0.927, 0.087]}, {"box": "red_2", "place": [0.6304,
    0.2671]}, {"box": "blue_1", "place": [0.3461, 0.2187]}, {"box": "green_4", "place": [0.961, 0.2043]},
    {"box": "blue_5", "place": [0.3793, 0.3194]}, {"box": "green_3", "place": [0.995, 0.3217]}, {"box":
    "red_4", "place": [0.7255, 0.3441]}, {"box": "red_3", "place": [0.6816, 0.4582]}, {"box": "blue_4",
    "place": [0.3473, 0.4133]}, {"box": "blue_3", "place": [0.2179, 0.4213]}, {"box": "red_1", "place":
    [0.5279, 0.3337]}, {"box": "green_2", "place": [1.029, 0.439]}, {"box": "blue_6", "place": [0.1847,
    0.3206]}, {"box": "red_5", "place": [0.5596, 0.4518]}, {"box": "blue_2", "place": [0.2167, 0.2267]}]',
  cost: 17.784198, lower_bound: 13.582523, bound_method: 'each box off its outline moved once (2 handling
    + distance to its outline band / v_max), plus home to the nearest box and the least start-to-outline
    gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0281}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.305, 0.449]
  red_2:
    color: red
    position: [1.08, 0.12]
  red_3:
    color: red
    position: [0.965, 0.74]
  red_4:
    color: red
    position: [0.977, 0.472]
  red_5:
    color: red
    position: [0.042, 0.616]
  blue_1:
    color: blue
    position: [0.606, 0.204]
  blue_2:
    color: blue
    position: [0.816, 0.222]
  blue_3:
    color: blue
    position: [0.374, 0.712]
  blue_4:
    color: blue
    position: [0.669, 0.708]
  blue_5:
    color: blue
    position: [1.022, 0.227]
  blue_6:
    color: blue
    position: [1.112, 0.214]
  green_1:
    color: green
    position: [0.533, 0.062]
  green_2:
    color: green
    position: [0.998, 0.599]
  green_3:
    color: green
    position: [0.621, 0.504]
  green_4:
    color: green
    position: [0.669, 0.435]
bowls:
  bowl_1:
    center: [0.204, 0.588]
    radius: 0.042
  bowl_2:
    center: [0.762, 0.742]
    radius: 0.051
  bowl_3:
    center: [0.476, 0.465]
    radius: 0.059
shapes:
- type: circle
  color: red
  center: [0.625, 0.371]
  radius: 0.104
- type: polygon
  color: blue
  vertices:
  - [0.385, 0.411]
  - [0.191, 0.423]
  - [0.179, 0.229]
  - [0.373, 0.217]
- type: line
  color: green
  start: [1.029, 0.439]
  end: [0.927, 0.087]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
