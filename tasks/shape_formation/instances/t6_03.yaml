task: shape_formation
id: t6_03
tier: 6
seed: 7600004
reference: {answer: '[{"box": "red_3", "place": [0.6571, 0.5118]}, {"box": "blue_3", "place": [0.3128,
    0.4779]}, {"box": "green_5", "place": [0.7687, 0.4323]}, {"box": "green_6", "place": [0.9247, 0.4337]},
    {"box": "blue_4", "place": [0.4428, 0.5249]}, {"box": "green_4", "place": [0.846, 0.511]}, {"box":
    "blue_1", "place": [0.3376, 0.6139]}, {"box": "green_1", "place": [0.7693, 0.3543]}, {"box": "green_3",
    "place": [0.9253, 0.3557]}, {"box": "red_2", "place": [0.6959, 0.6128]}, {"box": "blue_6", "place":
    [0.232, 0.703]}, {"box": "blue_5", "place": [0.2075, 0.567]}, {"box": "blue_2", "place": [0.183, 0.4311]},
    {"box": "red_5", "place": [0.5211, 0.622]}, {"box": "red_4", "place": [0.5491, 0.5175]}, {"box": "green_2",
    "place": [0.848, 0.277]}, {"box": "red_1", "place": [0.6118, 0.6809]}]', cost: 20.880821, lower_bound: 15.951374,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0503}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.136, 0.039]
  red_2:
    color: red
    position: [1.052, 0.15]
  red_3:
    color: red
    position: [1.056, 0.048]
  red_4:
    color: red
    position: [0.344, 0.362]
  red_5:
    color: red
    position: [0.033, 0.372]
  blue_1:
    color: blue
    position: [1.08, 0.543]
  blue_2:
    color: blue
    position: [0.153, 0.343]
  blue_3:
    color: blue
    position: [0.699, 0.363]
  blue_4:
    color: blue
    position: [1.016, 0.399]
  blue_5:
    color: blue
    position: [0.247, 0.617]
  blue_6:
    color: blue
    position: [0.955, 0.733]
  green_1:
    color: green
    position: [0.082, 0.637]
  green_2:
    color: green
    position: [0.414, 0.288]
  green_3:
    color: green
    position: [0.996, 0.179]
  green_4:
    color: green
    position: [0.331, 0.63]
  green_5:
    color: green
    position: [0.179, 0.612]
  green_6:
    color: green
    position: [0.809, 0.735]
bowls:
  bowl_1:
    center: [0.911, 0.658]
    radius: 0.052
  bowl_2:
    center: [0.094, 0.24]
    radius: 0.045
  bowl_3:
    center: [0.74, 0.178]
    radius: 0.068
  bowl_4:
    center: [0.681, 0.732]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.607, 0.589]
  radius: 0.092
- type: polygon
  color: blue
  vertices:
  - [0.232, 0.703]
  - [0.183, 0.431]
  - [0.443, 0.525]
- type: polygon
  color: green
  vertices:
  - [0.964, 0.395]
  - [0.846, 0.511]
  - [0.73, 0.393]
  - [0.848, 0.277]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
