task: shape_formation
id: t4_06
tier: 4
seed: 7400007
reference: {answer: '[{"box": "blue_3", "place": [0.1141, 0.6556]}, {"box": "red_2", "place": [0.8531,
    0.1424]}, {"box": "blue_6", "place": [0.2634, 0.5637]}, {"box": "blue_2", "place": [0.2135, 0.5324]},
    {"box": "blue_1", "place": [0.1152, 0.5966]}, {"box": "red_5", "place": [0.9095, 0.2292]}, {"box":
    "red_1", "place": [0.9182, 0.062]}, {"box": "red_3", "place": [1.0148, 0.0991]}, {"box": "red_4",
    "place": [1.0094, 0.2024]}, {"box": "blue_4", "place": [0.2699, 0.6809]}, {"box": "blue_5", "place":
    [0.2185, 0.7091]}]', cost: 13.902576, lower_bound: 10.914915, bound_method: 'each box off its outline
    moved once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the
    least start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt,
  seconds: 0.0198}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.923, 0.147]
  red_2:
    color: red
    position: [0.072, 0.626]
  red_3:
    color: red
    position: [1.08, 0.148]
  red_4:
    color: red
    position: [1.153, 0.169]
  red_5:
    color: red
    position: [0.169, 0.629]
  blue_1:
    color: blue
    position: [0.155, 0.191]
  blue_2:
    color: blue
    position: [0.478, 0.426]
  blue_3:
    color: blue
    position: [0.283, 0.033]
  blue_4:
    color: blue
    position: [1.166, 0.722]
  blue_5:
    color: blue
    position: [0.766, 0.725]
  blue_6:
    color: blue
    position: [1.038, 0.247]
bowls:
  bowl_1:
    center: [0.636, 0.588]
    radius: 0.065
  bowl_2:
    center: [0.955, 0.528]
    radius: 0.046
  bowl_3:
    center: [0.403, 0.32]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [0.941, 0.147]
  radius: 0.088
- type: polygon
  color: blue
  vertices:
  - [0.064, 0.63]
  - [0.26, 0.502]
  - [0.273, 0.737]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
