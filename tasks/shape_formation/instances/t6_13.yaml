task: shape_formation
id: t6_13
tier: 6
seed: 7600014
reference: {answer: '[{"box": "green_2", "place": [0.5847333333333333, 0.4059333333333333]}, {"box": "blue_1",
    "place": [0.27392300674908976, 0.1568449048883824]}, {"box": "red_2", "place": [1.0811326049058978,
    0.4750883324386019]}, {"box": "blue_3", "place": [0.37795381607155193, 0.18731406745656715]}, {"box":
    "red_4", "place": [0.9587293254933305, 0.4984380067715589]}, {"box": "red_3", "place": [1.1411641583393346,
    0.5842853227578162]}, {"box": "blue_4", "place": [0.2953465444549457, 0.2829382424794265]}, {"box":
    "red_5", "place": [0.9431114919153505, 0.6220658894547818]}, {"box": "red_1", "place": [1.0558624193460868,
    0.6751224485772409]}, {"box": "blue_6", "place": [0.17473774929268338, 0.23792362299593625]}, {"box":
    "green_5", "place": [0.4866, 0.4386]}, {"box": "blue_2", "place": [0.2167943408447894, 0.3570839657269033]},
    {"box": "green_4", "place": [0.47526666666666667, 0.5739333333333333]}, {"box": "green_3", "place":
    [0.5812666666666666, 0.6100666666666666]}, {"box": "green_6", "place": [0.6794, 0.5774]}, {"box":
    "green_1", "place": [0.6907333333333333, 0.44206666666666666]}, {"box": "blue_5", "place": [0.14975133878506539,
    0.133406879208426]}]', cost: 21.562084, lower_bound: 19.13744, bound_method: 'the larger of the least
    f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance to
    its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 2.6177}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.965, 0.679]
  red_2:
    color: red
    position: [0.545, 0.181]
  red_3:
    color: red
    position: [1.012, 0.508]
  red_4:
    color: red
    position: [0.521, 0.278]
  red_5:
    color: red
    position: [0.387, 0.358]
  blue_1:
    color: blue
    position: [1.097, 0.225]
  blue_2:
    color: blue
    position: [0.418, 0.506]
  blue_3:
    color: blue
    position: [1.055, 0.411]
  blue_4:
    color: blue
    position: [1.042, 0.64]
  blue_5:
    color: blue
    position: [1.118, 0.098]
  blue_6:
    color: blue
    position: [1.136, 0.709]
  green_1:
    color: green
    position: [1.023, 0.27]
  green_2:
    color: green
    position: [0.985, 0.137]
  green_3:
    color: green
    position: [0.728, 0.497]
  green_4:
    color: green
    position: [0.063, 0.353]
  green_5:
    color: green
    position: [0.218, 0.021]
  green_6:
    color: green
    position: [0.98, 0.4]
bowls:
  bowl_1:
    center: [0.244, 0.516]
    radius: 0.047
  bowl_2:
    center: [0.933, 0.325]
    radius: 0.053
  bowl_3:
    center: [0.79, 0.143]
    radius: 0.045
  bowl_4:
    center: [0.179, 0.68]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [1.036, 0.571]
  radius: 0.106
- type: polygon
  color: blue
  vertices:
  - [0.221, 0.369]
  - [0.137, 0.131]
  - [0.386, 0.178]
- type: polygon
  color: green
  vertices:
  - [0.49, 0.398]
  - [0.693, 0.415]
  - [0.676, 0.618]
  - [0.473, 0.601]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.9
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.841, 1.159]
