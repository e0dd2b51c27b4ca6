task: shape_formation
id: t5_11
tier: 5
seed: 7500012
reference: {answer: '[{"box": "green_1", "place": [0.239, 0.176]}, {"box": "blue_6", "place": [0.3980000000000001,
    0.3106]}, {"box": "red_5", "place": [0.664750865395833, 0.5152334009603372]}, {"box": "green_4", "place":
    [0.185, 0.29733333333333334]}, {"box": "blue_3", "place": [0.3236, 0.36499999999999994]}, {"box":
    "green_3", "place": [0.13100000000000003, 0.41866666666666663]}, {"box": "blue_1", "place": [0.296,
    0.4774]}, {"box": "green_2", "place": [0.07700000000000001, 0.54]}, {"box": "red_3", "place": [0.6787479803949659,
    0.6260319750632255]}, {"box": "blue_4", "place": [0.5180000000000001, 0.3546]}, {"box": "red_4", "place":
    [0.7658012248856437, 0.4676827111807746]}, {"box": "blue_2", "place": [0.4904, 0.467]}, {"box": "red_2",
    "place": [0.7884490326986819, 0.6469585699842719]}, {"box": "red_1", "place": [0.8422508966248754,
    0.5490933428113911]}, {"box": "blue_5", "place": [0.416, 0.5214]}]', cost: 14.900335, lower_bound: 14.235936,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3557}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.034, 0.3]
  red_2:
    color: red
    position: [0.548, 0.482]
  red_3:
    color: red
    position: [0.094, 0.588]
  red_4:
    color: red
    position: [0.812, 0.071]
  red_5:
    color: red
    position: [0.189, 0.17]
  blue_1:
    color: blue
    position: [0.231, 0.484]
  blue_2:
    color: blue
    position: [0.815, 0.423]
  blue_3:
    color: blue
    position: [0.086, 0.31]
  blue_4:
    color: blue
    position: [0.633, 0.395]
  blue_5:
    color: blue
    position: [1.024, 0.539]
  blue_6:
    color: blue
    position: [0.121, 0.183]
  green_1:
    color: green
    position: [0.392, 0.028]
  green_2:
    color: green
    position: [0.262, 0.556]
  green_3:
    color: green
    position: [0.158, 0.452]
  green_4:
    color: green
    position: [0.637, 0.583]
bowls:
  bowl_1:
    center: [0.451, 0.18]
    radius: 0.058
  bowl_2:
    center: [0.498, 0.603]
    radius: 0.067
  bowl_3:
    center: [0.852, 0.327]
    radius: 0.047
shapes:
- type: circle
  color: red
  center: [0.748, 0.561]
  radius: 0.095
- type: polygon
  color: blue
  vertices:
  - [0.53, 0.359]
  - [0.464, 0.539]
  - [0.284, 0.473]
  - [0.35, 0.293]
- type: line
  color: green
  start: [0.239, 0.176]
  end: [0.077, 0.54]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 17.9
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.832, 1.168]
