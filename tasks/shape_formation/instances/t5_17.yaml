task: shape_formation
id: t5_17
tier: 5
seed: 7500018
reference: {answer: '[{"box": "blue_5", "place": [0.4322, 0.4026]}, {"box": "red_4", "place": [0.9975133471097095,
    0.5508951909731884]}, {"box": "red_5", "place": [1.069976758437655, 0.6108421382742617]}, {"box":
    "green_2", "place": [0.687, 0.468]}, {"box": "blue_4", "place": [0.5394, 0.5022]}, {"box": "blue_1",
    "place": [0.3906, 0.5538]}, {"box": "red_1", "place": [1.14938211887106, 0.5604499642147742]}, {"box":
    "blue_2", "place": [0.48380000000000006, 0.5514]}, {"box": "green_4", "place": [0.683, 0.07600000000000001]},
    {"box": "red_2", "place": [1.125993919179895, 0.46935894057793687]}, {"box": "blue_6", "place": [0.5254,
    0.4002]}, {"box": "red_3", "place": [1.0321338564016802, 0.46345376595983884]}, {"box": "green_1",
    "place": [0.6843333333333333, 0.20666666666666672]}, {"box": "blue_3", "place": [0.3766, 0.4518]},
    {"box": "green_3", "place": [0.6856666666666668, 0.3373333333333334]}]', cost: 18.824605, lower_bound: 17.782128,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3968}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.154, 0.741]
  red_2:
    color: red
    position: [0.344, 0.15]
  red_3:
    color: red
    position: [0.27, 0.16]
  red_4:
    color: red
    position: [0.543, 0.519]
  red_5:
    color: red
    position: [0.788, 0.71]
  blue_1:
    color: blue
    position: [0.248, 0.574]
  blue_2:
    color: blue
    position: [1.141, 0.514]
  blue_3:
    color: blue
    position: [0.151, 0.054]
  blue_4:
    color: blue
    position: [0.719, 0.348]
  blue_5:
    color: blue
    position: [0.705, 0.025]
  blue_6:
    color: blue
    position: [1.163, 0.104]
  green_1:
    color: green
    position: [0.996, 0.351]
  green_2:
    color: green
    position: [0.811, 0.632]
  green_3:
    color: green
    position: [0.38, 0.503]
  green_4:
    color: green
    position: [0.173, 0.235]
bowls:
  bowl_1:
    center: [0.345, 0.06]
    radius: 0.053
  bowl_2:
    center: [0.792, 0.158]
    radius: 0.063
  bowl_3:
    center: [0.554, 0.624]
    radius: 0.062
shapes:
- type: circle
  color: red
  center: [1.075, 0.531]
  radius: 0.08
- type: polygon
  color: blue
  vertices:
  - [0.524, 0.39]
  - [0.545, 0.543]
  - [0.392, 0.564]
  - [0.371, 0.411]
- type: line
  color: green
  start: [0.687, 0.468]
  end: [0.683, 0.076]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 22.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.801, 1.199]
