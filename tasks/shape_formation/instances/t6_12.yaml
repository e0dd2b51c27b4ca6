task: shape_formation
id: t6_12
tier: 6
seed: 7600013
reference: {answer: '[{"box": "green_1", "place": [0.8939999999999999, 0.2139999999999999]}, {"box": "blue_3",
    "place": [0.7655780190147944, 0.3104171329953292]}, {"box": "blue_2", "place": [0.7911492132514876,
    0.5158396797106889]}, {"box": "blue_6", "place": [0.701192702507161, 0.4833945155603694]}, {"box":
    "red_2", "place": [0.2364876567169154, 0.4868421259242164]}, {"box": "red_5", "place": [0.1258641052754382,
    0.5388976178934216]}, {"box": "blue_5", "place": [0.6002957052928954, 0.43494397729411316]}, {"box":
    "red_1", "place": [0.32017992893670566, 0.5759653437093124]}, {"box": "blue_1", "place": [0.6730691251996936,
    0.3734231904045329]}, {"box": "green_6", "place": [0.958, 0.33]}, {"box": "green_5", "place": [1.0999999999999999,
    0.176]}, {"box": "green_4", "place": [1.036, 0.060000000000000026]}, {"box": "green_3", "place": [0.92,
    0.124]}, {"box": "green_2", "place": [1.0739999999999998, 0.266]}, {"box": "blue_4", "place": [0.7826413457663625,
    0.40423647681757735]}, {"box": "red_4", "place": [0.26128104632276755, 0.683102013456466]}, {"box":
    "red_3", "place": [0.14118726274817317, 0.6601928990165835]}]', cost: 18.696867, lower_bound: 17.305818,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.2615}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.373, 0.423]
  red_2:
    color: red
    position: [0.516, 0.043]
  red_3:
    color: red
    position: [0.069, 0.647]
  red_4:
    color: red
    position: [1.064, 0.731]
  red_5:
    color: red
    position: [0.308, 0.306]
  blue_1:
    color: blue
    position: [0.227, 0.064]
  blue_2:
    color: blue
    position: [0.937, 0.559]
  blue_3:
    color: blue
    position: [1.018, 0.311]
  blue_4:
    color: blue
    position: [1.152, 0.38]
  blue_5:
    color: blue
    position: [0.089, 0.089]
  blue_6:
    color: blue
    position: [0.949, 0.679]
  green_1:
    color: green
    position: [0.568, 0.074]
  green_2:
    color: green
    position: [1.083, 0.372]
  green_3:
    color: green
    position: [0.977, 0.105]
  green_4:
    color: green
    position: [1.126, 0.031]
  green_5:
    color: green
    position: [1.177, 0.652]
  green_6:
    color: green
    position: [1.055, 0.562]
bowls:
  bowl_1:
    center: [0.761, 0.738]
    radius: 0.051
  bowl_2:
    center: [0.374, 0.68]
    radius: 0.07
  bowl_3:
    center: [0.944, 0.751]
    radius: 0.044
  bowl_4:
    center: [0.089, 0.379]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [0.217, 0.589]
  radius: 0.104
- type: polygon
  color: blue
  vertices:
  - [0.792, 0.527]
  - [0.59, 0.43]
  - [0.775, 0.304]
- type: polygon
  color: green
  vertices:
  - [0.862, 0.156]
  - [1.036, 0.06]
  - [1.132, 0.234]
  - [0.958, 0.33]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 22.5
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.821, 1.179]
