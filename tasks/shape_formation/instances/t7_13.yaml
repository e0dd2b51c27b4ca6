task: shape_formation
id: t7_13
tier: 7
seed: 7700014
reference: {answer: '[{"box": "yellow_3", "place": [0.1746666666666667, 0.10633333333333334]}, {"box":
    "red_1", "place": [0.2951155214893796, 0.4712580830823217]}, {"box": "green_5", "place": [0.5004,
    0.3839999999999999]}, {"box": "blue_6", "place": [0.9970084292251877, 0.635139900180377]}, {"box":
    "green_6", "place": [0.6393333333333332, 0.5282666666666667]}, {"box": "green_3", "place": [0.7276,
    0.47000000000000003]}, {"box": "green_4", "place": [0.7029333333333333, 0.33333333333333337]}, {"box":
    "yellow_4", "place": [0.38, 0.041]}, {"box": "blue_2", "place": [0.9962008220409387, 0.5311236543494445]},
    {"box": "red_3", "place": [0.3923844785106204, 0.6051373169494452]}, {"box": "green_1", "place": [0.5250666666666667,
    0.5206666666666666]}, {"box": "red_5", "place": [0.3923844785106204, 0.5028626830505549]}, {"box":
    "red_2", "place": [0.23500000000000001, 0.554]}, {"box": "red_4", "place": [0.2951155214893796, 0.6367419169176785]},
    {"box": "yellow_2", "place": [0.07200000000000001, 0.139]}, {"box": "blue_4", "place": [0.918128906142063,
    0.569739789269685]}, {"box": "blue_5", "place": [1.086708157115528, 0.5828515371371574]}, {"box":
    "blue_3", "place": [1.0697007415559572, 0.6838955942851962]}, {"box": "blue_1", "place": [1.092305704598031,
    0.49558486965385323]}, {"box": "green_2", "place": [0.5886666666666667, 0.3257333333333333]}, {"box":
    "yellow_1", "place": [0.2773333333333333, 0.07366666666666666]}]', cost: 21.508219, lower_bound: 19.674288,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.6093}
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
t_max: 25.9
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.804, 1.196]
