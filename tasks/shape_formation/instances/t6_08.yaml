task: shape_formation
id: t6_08
tier: 6
seed: 7600009
reference: {answer: '[{"box": "blue_1", "place": [0.2461, 0.4443]}, {"box": "green_6", "place": [0.66,
    0.353]}, {"box": "blue_4", "place": [0.1926, 0.5533]}, {"box": "green_3", "place": [0.6467, 0.4637]},
    {"box": "green_5", "place": [0.6953, 0.5257]}, {"box": "red_3", "place": [0.9373, 0.2987]}, {"box":
    "green_2", "place": [0.8193, 0.4283]}, {"box": "green_4", "place": [0.806, 0.539]}, {"box": "red_1",
    "place": [1.0355, 0.2385]}, {"box": "green_1", "place": [0.7707, 0.3663]}, {"box": "red_4", "place":
    [0.8938, 0.1174]}, {"box": "blue_6", "place": [0.2976, 0.5527]}, {"box": "red_2", "place": [0.8497,
    0.2239]}, {"box": "red_5", "place": [1.0086, 0.1265]}, {"box": "blue_2", "place": [0.1933, 0.3534]},
    {"box": "blue_5", "place": [0.1253, 0.4523]}, {"box": "blue_3", "place": [0.073, 0.5438]}]', cost: 18.466219,
  lower_bound: 13.632691, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0475}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.032, 0.539]
  red_2:
    color: red
    position: [0.501, 0.764]
  red_3:
    color: red
    position: [0.608, 0.638]
  red_4:
    color: red
    position: [0.419, 0.613]
  red_5:
    color: red
    position: [0.89, 0.222]
  blue_1:
    color: blue
    position: [0.508, 0.313]
  blue_2:
    color: blue
    position: [0.791, 0.03]
  blue_3:
    color: blue
    position: [0.091, 0.537]
  blue_4:
    color: blue
    position: [0.341, 0.479]
  blue_5:
    color: blue
    position: [0.157, 0.072]
  blue_6:
    color: blue
    position: [0.88, 0.051]
  green_1:
    color: green
    position: [0.986, 0.457]
  green_2:
    color: green
    position: [1.037, 0.486]
  green_3:
    color: green
    position: [0.257, 0.566]
  green_4:
    color: green
    position: [1.035, 0.713]
  green_5:
    color: green
    position: [0.543, 0.589]
  green_6:
    color: green
    position: [0.211, 0.538]
bowls:
  bowl_1:
    center: [0.899, 0.701]
    radius: 0.063
  bowl_2:
    center: [0.491, 0.643]
    radius: 0.041
  bowl_3:
    center: [0.308, 0.113]
    radius: 0.045
  bowl_4:
    center: [0.26, 0.686]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.945, 0.201]
  radius: 0.098
- type: polygon
  color: blue
  vertices:
  - [0.063, 0.543]
  - [0.199, 0.345]
  - [0.302, 0.562]
- type: polygon
  color: green
  vertices:
  - [0.66, 0.353]
  - [0.826, 0.373]
  - [0.806, 0.539]
  - [0.64, 0.519]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
