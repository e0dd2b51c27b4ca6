task: shape_formation
id: t7_00
tier: 7
seed: 7700001
reference: {answer: '[{"box": "blue_4", "place": [0.41904383620237107, 0.19882614164202891]}, {"box":
    "blue_2", "place": [0.3260542861338523, 0.19446929583931474]}, {"box": "red_5", "place": [0.19617598751481524,
    0.2137181366793172]}, {"box": "yellow_4", "place": [0.882, 0.152]}, {"box": "blue_1", "place": [0.4764395640958893,
    0.2938382083182696]}, {"box": "red_2", "place": [0.21930059128181204, 0.39676822408920387]}, {"box":
    "red_1", "place": [0.09299825203574523, 0.2622698936121336]}, {"box": "green_3", "place": [0.16293333333333335,
    0.5868]}, {"box": "red_4", "place": [0.10729004314012305, 0.37540106927508277]}, {"box": "green_2",
    "place": [0.25520000000000004, 0.5316]}, {"box": "yellow_2", "place": [1.114, 0.2]}, {"box": "blue_6",
    "place": [0.5271858032911247, 0.21534783105836627]}, {"box": "green_4", "place": [0.2968, 0.7084]},
    {"box": "blue_5", "place": [0.40803907975798837, 0.37921399533856925]}, {"box": "red_3", "place":
    [0.27423512602750433, 0.29684267634426253]}, {"box": "yellow_3", "place": [0.998, 0.176]}, {"box":
    "green_1", "place": [0.38906666666666667, 0.6532]}, {"box": "blue_3", "place": [0.36555990038042874,
    0.29648379338743625]}, {"box": "yellow_1", "place": [0.766, 0.128]}, {"box": "green_6", "place": [0.3397333333333334,
    0.5452]}, {"box": "green_5", "place": [0.2122666666666667, 0.6948]}]', cost: 25.70066, lower_bound: 24.167666,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 4.0117}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.333, 0.393]
  red_2:
    color: red
    position: [0.91, 0.558]
  red_3:
    color: red
    position: [0.759, 0.398]
  red_4:
    color: red
    position: [0.071, 0.572]
  red_5:
    color: red
    position: [0.347, 0.141]
  blue_1:
    color: blue
    position: [0.896, 0.212]
  blue_2:
    color: blue
    position: [0.367, 0.07]
  blue_3:
    color: blue
    position: [1.076, 0.692]
  blue_4:
    color: blue
    position: [0.785, 0.04]
  blue_5:
    color: blue
    position: [0.856, 0.727]
  blue_6:
    color: blue
    position: [1.062, 0.165]
  green_1:
    color: green
    position: [1.073, 0.28]
  green_2:
    color: green
    position: [0.234, 0.146]
  green_3:
    color: green
    position: [0.123, 0.083]
  green_4:
    color: green
    position: [0.771, 0.462]
  green_5:
    color: green
    position: [0.455, 0.586]
  green_6:
    color: green
    position: [0.958, 0.024]
  yellow_1:
    color: yellow
    position: [0.608, 0.144]
  yellow_2:
    color: yellow
    position: [0.522, 0.768]
  yellow_3:
    color: yellow
    position: [0.991, 0.206]
  yellow_4:
    color: yellow
    position: [0.21, 0.272]
bowls:
  bowl_1:
    center: [0.583, 0.406]
    radius: 0.056
  bowl_2:
    center: [0.82, 0.611]
    radius: 0.066
  bowl_3:
    center: [0.592, 0.612]
    radius: 0.064
  bowl_4:
    center: [1.02, 0.391]
    radius: 0.043
shapes:
- type: circle
  color: red
  center: [0.178, 0.309]
  radius: 0.097
- type: polygon
  color: blue
  vertices:
  - [0.538, 0.217]
  - [0.401, 0.388]
  - [0.322, 0.184]
- type: polygon
  color: green
  vertices:
  - [0.394, 0.664]
  - [0.232, 0.738]
  - [0.158, 0.576]
  - [0.32, 0.502]
- type: line
  color: yellow
  start: [0.766, 0.128]
  end: [1.114, 0.2]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 30.9
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.817, 1.183]
