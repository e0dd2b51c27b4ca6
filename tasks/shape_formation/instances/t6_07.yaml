task: shape_formation
id: t6_07
tier: 6
seed: 7600008
reference: {answer: '[{"box": "blue_6", "place": [0.43939431950977836, 0.3049310841325428]}, {"box": "blue_2",
    "place": [0.4128709934520003, 0.40601998722067817]}, {"box": "red_1", "place": [0.655000356865909,
    0.3272465403343697]}, {"box": "green_4", "place": [0.9094, 0.5492]}, {"box": "red_3", "place": [0.7785583841974628,
    0.3508164946138641]}, {"box": "blue_1", "place": [0.583962078433069, 0.43410378155186635]}, {"box":
    "red_5", "place": [0.6392351852353066, 0.20245235687111646]}, {"box": "red_4", "place": [0.7530498006606726,
    0.1488952641720303]}, {"box": "green_5", "place": [0.9973999999999998, 0.6132]}, {"box": "red_2",
    "place": [0.8391562730406491, 0.2405893440086195]}, {"box": "blue_4", "place": [0.5093142995978773,
    0.36095897812946365]}, {"box": "green_1", "place": [0.8382, 0.5916000000000001]}, {"box": "green_2",
    "place": [0.9638, 0.6964]}, {"box": "blue_5", "place": [0.499783255596072, 0.4662878103298018]}, {"box":
    "blue_3", "place": [0.39907120505418825, 0.49420798275725475]}, {"box": "green_3", "place": [0.8046000000000001,
    0.6748000000000001]}, {"box": "green_6", "place": [0.8926000000000001, 0.7388]}]', cost: 18.868765,
  lower_bound: 17.907544, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 0.9038}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.501, 0.465]
  red_2:
    color: red
    position: [1.007, 0.453]
  red_3:
    color: red
    position: [1.022, 0.755]
  red_4:
    color: red
    position: [0.187, 0.152]
  red_5:
    color: red
    position: [0.147, 0.35]
  blue_1:
    color: blue
    position: [0.838, 0.317]
  blue_2:
    color: blue
    position: [0.338, 0.383]
  blue_3:
    color: blue
    position: [0.394, 0.65]
  blue_4:
    color: blue
    position: [1.001, 0.045]
  blue_5:
    color: blue
    position: [1.096, 0.638]
  blue_6:
    color: blue
    position: [0.539, 0.099]
  green_1:
    color: green
    position: [0.05, 0.524]
  green_2:
    color: green
    position: [0.823, 0.632]
  green_3:
    color: green
    position: [0.088, 0.636]
  green_4:
    color: green
    position: [0.606, 0.387]
  green_5:
    color: green
    position: [0.63, 0.149]
  green_6:
    color: green
    position: [0.655, 0.724]
bowls:
  bowl_1:
    center: [0.559, 0.739]
    radius: 0.046
  bowl_2:
    center: [0.386, 0.145]
    radius: 0.048
  bowl_3:
    center: [0.685, 0.475]
    radius: 0.06
  bowl_4:
    center: [0.562, 0.279]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [0.733, 0.254]
  radius: 0.107
- type: polygon
  color: blue
  vertices:
  - [0.389, 0.497]
  - [0.442, 0.295]
  - [0.591, 0.441]
- type: polygon
  color: green
  vertices:
  - [0.919, 0.758]
  - [0.787, 0.662]
  - [0.883, 0.53]
  - [1.015, 0.626]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 22.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.808, 1.192]
