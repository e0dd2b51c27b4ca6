task: shape_formation
id: t5_18
tier: 5
seed: 7500019
reference: {answer: '[{"box": "green_1", "place": [0.927, 0.08700000000000002]}, {"box": "red_2", "place":
    [0.6184697859689514, 0.2672052202434598]}, {"box": "blue_1", "place": [0.34713333333333324, 0.21860000000000002]},
    {"box": "green_4", "place": [0.961, 0.20433333333333337]}, {"box": "blue_5", "place": [0.3794, 0.32046666666666657]},
    {"box": "green_3", "place": [0.995, 0.32166666666666666]}, {"box": "red_4", "place": [0.7216967545323781,
    0.3327150465207936]}, {"box": "red_3", "place": [0.6912920949338637, 0.4511333772486821]}, {"box":
    "blue_4", "place": [0.3462, 0.4134]}, {"box": "blue_3", "place": [0.21686666666666674, 0.4214]}, {"box":
    "red_1", "place": [0.5242673512426224, 0.345136251734855]}, {"box": "green_2", "place": [1.029, 0.439]},
    {"box": "blue_6", "place": [0.1846, 0.3195333333333334]}, {"box": "red_5", "place": [0.5692740133221843,
    0.4588101042522096]}, {"box": "blue_2", "place": [0.2178, 0.2266]}]', cost: 17.812343, lower_bound: 16.503978,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3567}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.305, 0.449]
  red_2:
    color: red
    position: [1.08, 0.12]
  red_3:
    color: red
    position: [0.965, 0.74]
  red_4:
    color: red
    position: [0.977, 0.472]
  red_5:
    color: red
    position: [0.042, 0.616]
  blue_1:
    color: blue
    position: [0.606, 0.204]
  blue_2:
    color: blue
    position: [0.816, 0.222]
  blue_3:
    color: blue
    position: [0.374, 0.712]
  blue_4:
    color: blue
    position: [0.669, 0.708]
  blue_5:
    color: blue
    position: [1.022, 0.227]
  blue_6:
    color: blue
    position: [1.112, 0.214]
  green_1:
    color: green
    position: [0.533, 0.062]
  green_2:
    color: green
    position: [0.998, 0.599]
  green_3:
    color: green
    position: [0.621, 0.504]
  green_4:
    color: green
    position: [0.669, 0.435]
bowls:
  bowl_1:
    center: [0.204, 0.588]
    radius: 0.042
  bowl_2:
    center: [0.762, 0.742]
    radius: 0.051
  bowl_3:
    center: [0.476, 0.465]
    radius: 0.059
shapes:
- type: circle
  color: red
  center: [0.625, 0.371]
  radius: 0.104
- type: polygon
  color: blue
  vertices:
  - [0.385, 0.411]
  - [0.191, 0.423]
  - [0.179, 0.229]
  - [0.373, 0.217]
- type: line
  color: green
  start: [1.029, 0.439]
  end: [0.927, 0.087]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 21.4
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.836, 1.164]
