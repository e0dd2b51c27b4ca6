task: shape_formation
id: t4_01
tier: 4
seed: 7400002
reference: {answer: '[{"box": "blue_2", "place": [0.7068292443845579, 0.44586135251894354]}, {"box": "blue_4",
    "place": [0.7322508283296194, 0.5030658728196796]}, {"box": "blue_1", "place": [0.7297501911529891,
    0.6060921244968491]}, {"box": "blue_6", "place": [0.6673581633167833, 0.5995245651982717]}, {"box":
    "red_3", "place": [0.08761671863552593, 0.182861125241625]}, {"box": "red_1", "place": [0.2204294877396374,
    0.324292359351534]}, {"box": "blue_5", "place": [0.5792983966264738, 0.5459882297672312]}, {"box":
    "red_2", "place": [0.10264520000301597, 0.3018238048047262]}, {"box": "blue_3", "place": [0.6164136484003953,
    0.49531518678652414]}, {"box": "red_4", "place": [0.27819569953407675, 0.21921601017644102]}, {"box":
    "red_5", "place": [0.19611289408774396, 0.13180670042567377]}]', cost: 13.456303, lower_bound: 12.64014,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.2552}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.428, 0.479]
  red_2:
    color: red
    position: [0.485, 0.56]
  red_3:
    color: red
    position: [0.629, 0.55]
  red_4:
    color: red
    position: [1.095, 0.449]
  red_5:
    color: red
    position: [1.101, 0.222]
  blue_1:
    color: blue
    position: [0.802, 0.599]
  blue_2:
    color: blue
    position: [0.8, 0.046]
  blue_3:
    color: blue
    position: [0.175, 0.215]
  blue_4:
    color: blue
    position: [0.829, 0.306]
  blue_5:
    color: blue
    position: [0.158, 0.324]
  blue_6:
    color: blue
    position: [0.921, 0.741]
bowls:
  bowl_1:
    center: [1.0, 0.43]
    radius: 0.049
  bowl_2:
    center: [0.445, 0.711]
    radius: 0.065
  bowl_3:
    center: [0.981, 0.141]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [0.177, 0.232]
  radius: 0.102
- type: polygon
  color: blue
  vertices:
  - [0.729, 0.637]
  - [0.553, 0.53]
  - [0.734, 0.431]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 16.2
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.805, 1.195]
