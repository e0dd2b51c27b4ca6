task: shape_formation
id: t5_07
tier: 5
seed: 7500008
reference: {answer: '[{"box": "blue_1", "place": [0.6000666666666666, 0.41953333333333337]}, {"box": "blue_3",
    "place": [0.6701999999999999, 0.5666]}, {"box": "green_2", "place": [0.916, 0.51]}, {"box": "red_1",
    "place": [0.534051699627301, 0.22738813981631067]}, {"box": "red_4", "place": [0.4506638549046515,
    0.0757062133604894]}, {"box": "green_4", "place": [0.984, 0.176]}, {"box": "blue_4", "place": [0.7479333333333333,
    0.5384666666666666]}, {"box": "green_3", "place": [0.9386666666666666, 0.39866666666666667]}, {"box":
    "green_1", "place": [0.9613333333333334, 0.28733333333333333]}, {"box": "red_2", "place": [0.5557459155324216,
    0.0556607382255922]}, {"box": "blue_2", "place": [0.7752666666666667, 0.42713333333333336]}, {"box":
    "red_5", "place": [0.6072824378196175, 0.14940532425435168]}, {"box": "blue_6", "place": [0.6778,
    0.39139999999999997]}, {"box": "blue_5", "place": [0.5727333333333333, 0.5308666666666667]}, {"box":
    "red_3", "place": [0.43725609211600847, 0.18183958434325614]}]', cost: 16.435869, lower_bound: 15.608544,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3857}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.915, 0.578]
  red_2:
    color: red
    position: [1.106, 0.054]
  red_3:
    color: red
    position: [0.768, 0.778]
  red_4:
    color: red
    position: [0.745, 0.344]
  red_5:
    color: red
    position: [1.101, 0.542]
  blue_1:
    color: blue
    position: [0.858, 0.049]
  blue_2:
    color: blue
    position: [1.039, 0.077]
  blue_3:
    color: blue
    position: [0.682, 0.469]
  blue_4:
    color: blue
    position: [1.069, 0.204]
  blue_5:
    color: blue
    position: [0.567, 0.474]
  blue_6:
    color: blue
    position: [0.779, 0.227]
  green_1:
    color: green
    position: [1.082, 0.41]
  green_2:
    color: green
    position: [0.714, 0.663]
  green_3:
    color: green
    position: [1.04, 0.464]
  green_4:
    color: green
    position: [0.4, 0.324]
bowls:
  bowl_1:
    center: [0.096, 0.42]
    radius: 0.064
  bowl_2:
    center: [0.371, 0.127]
    radius: 0.046
  bowl_3:
    center: [0.256, 0.625]
    radius: 0.052
shapes:
- type: circle
  color: red
  center: [0.517, 0.138]
  radius: 0.091
- type: polygon
  color: blue
  vertices:
  - [0.57, 0.542]
  - [0.611, 0.375]
  - [0.778, 0.416]
  - [0.737, 0.583]
- type: line
  color: green
  start: [0.984, 0.176]
  end: [0.916, 0.51]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 19.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.823, 1.177]
