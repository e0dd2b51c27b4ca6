task: shape_formation
id: t6_15
tier: 6
seed: 7600016
reference: {answer: '[{"box": "red_1", "place": [0.507, 0.064]}, {"box": "green_2", "place": [0.3054,
    0.4044]}, {"box": "red_5", "place": [0.4423, 0.263]}, {"box": "red_3", "place": [0.5717, 0.263]},
    {"box": "green_1", "place": [0.2537, 0.466]}, {"box": "blue_1", "place": [1.0046, 0.3181]}, {"box":
    "red_4", "place": [0.6116, 0.14]}, {"box": "blue_6", "place": [0.8991, 0.3248]}, {"box": "blue_3",
    "place": [0.9572, 0.413]}, {"box": "blue_4", "place": [1.0627, 0.406]}, {"box": "green_6", "place":
    [0.3983, 0.522]}, {"box": "blue_5", "place": [0.8522, 0.4197]}, {"box": "green_5", "place": [0.4027,
    0.4391]}, {"box": "green_4", "place": [0.3466, 0.5836]}, {"box": "green_3", "place": [0.2493, 0.5489]},
    {"box": "red_2", "place": [0.4024, 0.14]}, {"box": "blue_2", "place": [0.946, 0.23]}]', cost: 18.636232,
  lower_bound: 14.391041, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0323}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.494, 0.021]
  red_2:
    color: red
    position: [0.056, 0.162]
  red_3:
    color: red
    position: [0.53, 0.265]
  red_4:
    color: red
    position: [0.885, 0.267]
  red_5:
    color: red
    position: [0.178, 0.572]
  blue_1:
    color: blue
    position: [0.12, 0.551]
  blue_2:
    color: blue
    position: [0.41, 0.054]
  blue_3:
    color: blue
    position: [0.763, 0.742]
  blue_4:
    color: blue
    position: [0.896, 0.736]
  blue_5:
    color: blue
    position: [0.45, 0.722]
  blue_6:
    color: blue
    position: [0.354, 0.252]
  green_1:
    color: green
    position: [0.635, 0.211]
  green_2:
    color: green
    position: [0.487, 0.146]
  green_3:
    color: green
    position: [0.103, 0.651]
  green_4:
    color: green
    position: [0.358, 0.538]
  green_5:
    color: green
    position: [0.549, 0.382]
  green_6:
    color: green
    position: [1.152, 0.053]
bowls:
  bowl_1:
    center: [0.947, 0.081]
    radius: 0.068
  bowl_2:
    center: [1.009, 0.706]
    radius: 0.062
  bowl_3:
    center: [0.928, 0.551]
    radius: 0.058
  bowl_4:
    center: [0.785, 0.16]
    radius: 0.058
shapes:
- type: circle
  color: red
  center: [0.507, 0.174]
  radius: 0.11
- type: polygon
  color: blue
  vertices:
  - [0.946, 0.23]
  - [1.063, 0.406]
  - [0.852, 0.42]
- type: polygon
  color: green
  vertices:
  - [0.279, 0.395]
  - [0.425, 0.447]
  - [0.373, 0.593]
  - [0.227, 0.541]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
