task: shape_formation
id: t7_03
tier: 7
seed: 7700004
reference: {answer: '[{"box": "green_5", "place": [0.5242666666666667, 0.1345333333333332]}, {"box": "yellow_3",
    "place": [0.11666666666666665, 0.41733333333333333]}, {"box": "yellow_4", "place": [0.152, 0.52]},
    {"box": "red_1", "place": [0.7404744342814205, 0.6588263521016878]}, {"box": "green_4", "place": [0.6671999999999999,
    0.2644]}, {"box": "blue_1", "place": [0.44332340483541777, 0.2596533694737424]}, {"box": "blue_3",
    "place": [0.353679507553619, 0.3077305434349306]}, {"box": "yellow_2", "place": [0.046, 0.212]}, {"box":
    "red_4", "place": [0.6607646818206805, 0.5928847100705071]}, {"box": "green_2", "place": [0.5769333333333333,
    0.24986666666666663]}, {"box": "green_3", "place": [0.6228, 0.07559999999999997]}, {"box": "green_6",
    "place": [0.7130666666666666, 0.09013333333333338]}, {"box": "yellow_1", "place": [0.08133333333333333,
    0.31466666666666665]}, {"box": "blue_4", "place": [0.2816147666859056, 0.35640927210510354]}, {"box":
    "red_2", "place": [0.6988472420418482, 0.49669914255582265]}, {"box": "blue_5", "place": [0.36776243354496185,
    0.41050199315613883]}, {"box": "blue_6", "place": [0.4488492219807401, 0.34682267370414505]}, {"box":
    "green_1", "place": [0.7657333333333334, 0.2054666666666667]}, {"box": "red_5", "place": [0.8020933110978846,
    0.5031948346357304]}, {"box": "red_3", "place": [0.8278203307581661, 0.6033949606362516]}, {"box":
    "blue_2", "place": [0.44536080117714977, 0.4484852228373491]}]', cost: 23.323892, lower_bound: 21.729773,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 6.4363}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.188, 0.608]
  red_2:
    color: red
    position: [0.23, 0.127]
  red_3:
    color: red
    position: [0.955, 0.471]
  red_4:
    color: red
    position: [0.103, 0.198]
  red_5:
    color: red
    position: [0.832, 0.253]
  blue_1:
    color: blue
    position: [0.888, 0.346]
  blue_2:
    color: blue
    position: [1.15, 0.754]
  blue_3:
    color: blue
    position: [0.299, 0.206]
  blue_4:
    color: blue
    position: [0.05, 0.262]
  blue_5:
    color: blue
    position: [0.756, 0.518]
  blue_6:
    color: blue
    position: [0.611, 0.406]
  green_1:
    color: green
    position: [1.088, 0.398]
  green_2:
    color: green
    position: [0.739, 0.368]
  green_3:
    color: green
    position: [0.621, 0.166]
  green_4:
    color: green
    position: [1.116, 0.537]
  green_5:
    color: green
    position: [0.451, 0.089]
  green_6:
    color: green
    position: [1.109, 0.308]
  yellow_1:
    color: yellow
    position: [1.076, 0.138]
  yellow_2:
    color: yellow
    position: [0.191, 0.049]
  yellow_3:
    color: yellow
    position: [0.485, 0.277]
  yellow_4:
    color: yellow
    position: [0.328, 0.475]
bowls:
  bowl_1:
    center: [0.333, 0.692]
    radius: 0.063
  bowl_2:
    center: [0.874, 0.448]
    radius: 0.046
  bowl_3:
    center: [0.586, 0.66]
    radius: 0.057
  bowl_4:
    center: [0.937, 0.135]
    radius: 0.06
shapes:
- type: circle
  color: red
  center: [0.746, 0.571]
  radius: 0.088
- type: polygon
  color: blue
  vertices:
  - [0.273, 0.351]
  - [0.452, 0.255]
  - [0.445, 0.459]
- type: polygon
  color: green
  vertices:
  - [0.519, 0.123]
  - [0.692, 0.044]
  - [0.771, 0.217]
  - [0.598, 0.296]
- type: line
  color: yellow
  start: [0.046, 0.212]
  end: [0.152, 0.52]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 28.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.803, 1.197]
