task: shape_formation
id: t6_01
tier: 6
seed: 7600002
reference: {answer: '[{"box": "green_1", "place": [0.4416, 0.4908]}, {"box": "blue_4", "place": [0.8849717936461994,
    0.3514171403883116]}, {"box": "green_4", "place": [0.6464000000000001, 0.5692]}, {"box": "red_1",
    "place": [0.43964338553438, 0.25935036904803965]}, {"box": "red_3", "place": [0.374, 0.16900000000000007]},
    {"box": "green_5", "place": [0.5402666666666667, 0.4134666666666667]}, {"box": "blue_2", "place":
    [0.786762741688497, 0.3150334736210728]}, {"box": "red_2", "place": [0.54585661446562, 0.11316040103221497]},
    {"box": "blue_6", "place": [0.8727082669074773, 0.2270892152574651]}, {"box": "green_6", "place":
    [0.6218666666666667, 0.4769333333333333]}, {"box": "blue_5", "place": [1.0040883448769273, 0.3819470127625738]},
    {"box": "green_2", "place": [0.5477333333333334, 0.6465333333333334]}, {"box": "green_3", "place":
    [0.46613333333333334, 0.5830666666666667]}, {"box": "blue_1", "place": [0.9863102321214753, 0.27838674261802476]},
    {"box": "red_5", "place": [0.54585661446562, 0.22483959896778494]}, {"box": "red_4", "place": [0.43964338553437987,
    0.07864963095196045]}, {"box": "blue_3", "place": [0.9533216011453366, 0.1599275677491633]}]', cost: 19.581987,
  lower_bound: 17.903783, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 0.9361}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.59, 0.626]
  red_2:
    color: red
    position: [0.798, 0.358]
  red_3:
    color: red
    position: [0.141, 0.34]
  red_4:
    color: red
    position: [0.621, 0.228]
  red_5:
    color: red
    position: [1.169, 0.699]
  blue_1:
    color: blue
    position: [0.311, 0.332]
  blue_2:
    color: blue
    position: [0.545, 0.351]
  blue_3:
    color: blue
    position: [0.023, 0.192]
  blue_4:
    color: blue
    position: [0.403, 0.386]
  blue_5:
    color: blue
    position: [0.71, 0.729]
  blue_6:
    color: blue
    position: [0.738, 0.234]
  green_1:
    color: green
    position: [0.177, 0.187]
  green_2:
    color: green
    position: [1.034, 0.631]
  green_3:
    color: green
    position: [0.211, 0.609]
  green_4:
    color: green
    position: [0.888, 0.419]
  green_5:
    color: green
    position: [0.101, 0.112]
  green_6:
    color: green
    position: [0.684, 0.479]
bowls:
  bowl_1:
    center: [0.731, 0.577]
    radius: 0.06
  bowl_2:
    center: [0.14, 0.461]
    radius: 0.069
  bowl_3:
    center: [0.913, 0.521]
    radius: 0.062
  bowl_4:
    center: [1.09, 0.201]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.469, 0.169]
  radius: 0.095
- type: polygon
  color: blue
  vertices:
  - [1.016, 0.385]
  - [0.778, 0.324]
  - [0.95, 0.148]
- type: polygon
  color: green
  vertices:
  - [0.412, 0.514]
  - [0.56, 0.398]
  - [0.676, 0.546]
  - [0.528, 0.662]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 23.5
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.832, 1.168]
