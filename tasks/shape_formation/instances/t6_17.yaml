task: shape_formation
id: t6_17
tier: 6
seed: 7600018
reference: {answer: '[{"box": "green_3", "place": [0.3536, 0.1531]}, {"box": "blue_1", "place": [0.6,
    0.227]}, {"box": "blue_6", "place": [0.7255, 0.2405]}, {"box": "red_1", "place": [1.0217, 0.4479]},
    {"box": "red_5", "place": [1.0885, 0.5221]}, {"box": "green_2", "place": [0.4452, 0.2773]}, {"box":
    "green_4", "place": [0.2968, 0.2087]}, {"box": "red_3", "place": [0.9304, 0.4885]}, {"box": "blue_4",
    "place": [0.851, 0.254]}, {"box": "green_5", "place": [0.4569, 0.1844]}, {"box": "blue_5", "place":
    [0.6514, 0.3423]}, {"box": "blue_2", "place": [0.7028, 0.4576]}, {"box": "green_6", "place": [0.2851,
    0.3016]}, {"box": "red_2", "place": [1.0386, 0.6087]}, {"box": "blue_3", "place": [0.7769, 0.3562]},
    {"box": "green_1", "place": [0.3884, 0.3329]}, {"box": "red_4", "place": [0.9408, 0.5879]}]', cost: 21.231237,
  lower_bound: 15.799206, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0285}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.867, 0.116]
  red_2:
    color: red
    position: [0.145, 0.582]
  red_3:
    color: red
    position: [0.206, 0.278]
  red_4:
    color: red
    position: [0.227, 0.511]
  red_5:
    color: red
    position: [1.177, 0.36]
  blue_1:
    color: blue
    position: [0.3, 0.21]
  blue_2:
    color: blue
    position: [0.339, 0.656]
  blue_3:
    color: blue
    position: [0.837, 0.75]
  blue_4:
    color: blue
    position: [0.969, 0.211]
  blue_5:
    color: blue
    position: [0.036, 0.638]
  blue_6:
    color: blue
    position: [0.113, 0.408]
  green_1:
    color: green
    position: [0.601, 0.655]
  green_2:
    color: green
    position: [1.129, 0.249]
  green_3:
    color: green
    position: [0.334, 0.076]
  green_4:
    color: green
    position: [0.239, 0.192]
  green_5:
    color: green
    position: [0.974, 0.071]
  green_6:
    color: green
    position: [0.344, 0.774]
bowls:
  bowl_1:
    center: [0.946, 0.71]
    radius: 0.063
  bowl_2:
    center: [0.1, 0.736]
    radius: 0.045
  bowl_3:
    center: [0.471, 0.368]
    radius: 0.059
  bowl_4:
    center: [0.973, 0.359]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [1.004, 0.531]
  radius: 0.085
- type: polygon
  color: blue
  vertices:
  - [0.6, 0.227]
  - [0.851, 0.254]
  - [0.703, 0.458]
- type: polygon
  color: green
  vertices:
  - [0.27, 0.297]
  - [0.317, 0.142]
  - [0.472, 0.189]
  - [0.425, 0.344]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
