task: shape_formation
id: t4_16
tier: 4
seed: 7400017
reference: {answer: '[{"box": "red_5", "place": [0.36661194460442964, 0.14594840241984425]}, {"box": "red_2",
    "place": [0.39283572207215794, 0.35353097577126213]}, {"box": "red_1", "place": [0.2658134509836447,
    0.32930018165215574]}, {"box": "blue_5", "place": [0.6383347736894722, 0.2937824905684463]}, {"box":
    "blue_3", "place": [0.737357242477065, 0.17764779090467897]}, {"box": "red_4", "place": [0.24960626519517498,
    0.20100709584881132]}, {"box": "blue_1", "place": [0.6077978015496901, 0.2171659215350366]}, {"box":
    "blue_6", "place": [0.7373080246975705, 0.3862574978234876]}, {"box": "blue_4", "place": [0.788345975689053,
    0.3216174166900003]}, {"box": "blue_2", "place": [0.8188402266734143, 0.18964229767571514]}, {"box":
    "red_3", "place": [0.4551326171445925, 0.2402133443079266]}]', cost: 12.659603, lower_bound: 11.933245,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.5448}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.146, 0.58]
  red_2:
    color: red
    position: [0.51, 0.344]
  red_3:
    color: red
    position: [1.104, 0.272]
  red_4:
    color: red
    position: [1.033, 0.251]
  red_5:
    color: red
    position: [0.742, 0.042]
  blue_1:
    color: blue
    position: [0.18, 0.157]
  blue_2:
    color: blue
    position: [0.939, 0.376]
  blue_3:
    color: blue
    position: [0.744, 0.165]
  blue_4:
    color: blue
    position: [1.062, 0.588]
  blue_5:
    color: blue
    position: [0.348, 0.703]
  blue_6:
    color: blue
    position: [0.982, 0.618]
bowls:
  bowl_1:
    center: [0.392, 0.069]
    radius: 0.047
  bowl_2:
    center: [1.101, 0.731]
    radius: 0.068
  bowl_3:
    center: [1.106, 0.367]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.346, 0.254]
  radius: 0.11
- type: polygon
  color: blue
  vertices:
  - [0.767, 0.414]
  - [0.569, 0.229]
  - [0.828, 0.15]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 15.2
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.852, 1.148]
