task: shape_formation
id: t6_17
tier: 6
seed: 7600018
reference: {answer: '[{"box": "green_3", "place": [0.3583333333333333, 0.1545333333333333]}, {"box": "blue_1",
    "place": [0.6051407280717195, 0.2385292056754097]}, {"box": "blue_6", "place": [0.7129587438004819,
    0.23915094056817934]}, {"box": "red_1", "place": [1.0199274117397865, 0.4475055836880615]}, {"box":
    "red_5", "place": [1.0883297496117306, 0.5203466751470343]}, {"box": "green_2", "place": [0.4438,
    0.2819999999999999]}, {"box": "green_4", "place": [0.2982, 0.20400000000000001]}, {"box": "red_3",
    "place": [0.9295139321962715, 0.4900509377013542]}, {"box": "blue_4", "place": [0.8384684591343506,
    0.25265198564393415]}, {"box": "green_5", "place": [0.46166666666666667, 0.18586666666666665]}, {"box":
    "blue_5", "place": [0.6565480087889141, 0.3538212624295064]}, {"box": "blue_2", "place": [0.7101453984917255,
    0.44815093721410804]}, {"box": "green_6", "place": [0.2803333333333333, 0.3001333333333333]}, {"box":
    "red_2", "place": [1.0401912397830313, 0.6079102994596117]}, {"box": "blue_3", "place": [0.7842733592592087,
    0.34597455885892847]}, {"box": "green_1", "place": [0.3836666666666667, 0.3314666666666667]}, {"box":
    "red_4", "place": [0.94203766666918, 0.5891865040039386]}]', cost: 21.307867, lower_bound: 20.575622,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 1.6036}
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
t_max: 25.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.812, 1.188]
