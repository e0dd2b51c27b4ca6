task: shape_formation
id: t6_15
tier: 6
seed: 7600016
reference: {answer: '[{"box": "red_1", "place": [0.5000930428517755, 0.06421705987289011]}, {"box": "green_2",
    "place": [0.2755333333333334, 0.4047333333333333]}, {"box": "red_5", "place": [0.4480590525523104,
    0.26687607180522166]}, {"box": "blue_6", "place": [0.9987133739184703, 0.3092953317064168]}, {"box":
    "red_4", "place": [0.6092754134477076, 0.13350629920468543]}, {"box": "blue_2", "place": [0.9413085535848531,
    0.2394827108391266]}, {"box": "green_6", "place": [0.37646666666666667, 0.5832666666666667]}, {"box":
    "blue_5", "place": [0.8621716150239486, 0.41932510611215507]}, {"box": "green_5", "place": [0.4111333333333333,
    0.48593333333333333]}, {"box": "green_4", "place": [0.2854, 0.5618]}, {"box": "green_3", "place":
    [0.2408666666666667, 0.5020666666666667]}, {"box": "blue_1", "place": [0.8943940894333853, 0.33430981923039144]},
    {"box": "blue_3", "place": [0.967737170572843, 0.4123207564548825]}, {"box": "blue_4", "place": [1.0572837893834373,
    0.39740125582465774]}, {"box": "red_3", "place": [0.5771166388723559, 0.2587564567053368]}, {"box":
    "green_1", "place": [0.36660000000000004, 0.4262]}, {"box": "red_2", "place": [0.40045585227585057,
    0.14664411241186592]}]', cost: 18.771645, lower_bound: 17.161156, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 2.4376}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.494, 0.021]
  red_2:
    color: red
    position: [0.056, 0.162]
  red_3:
    color: red
    position: [0.53, 0.265]
  red_4:
    color: red
    position: [0.885, 0.267]
  red_5:
    color: red
    position: [0.178, 0.572]
  blue_1:
    color: blue
    position: [0.12, 0.551]
  blue_2:
    color: blue
    position: [0.41, 0.054]
  blue_3:
    color: blue
    position: [0.763, 0.742]
  blue_4:
    color: blue
    position: [0.896, 0.736]
  blue_5:
    color: blue
    position: [0.45, 0.722]
  blue_6:
    color: blue
    position: [0.354, 0.252]
  green_1:
    color: green
    position: [0.635, 0.211]
  green_2:
    color: green
    position: [0.487, 0.146]
  green_3:
    color: green
    position: [0.103, 0.651]
  green_4:
    color: green
    position: [0.358, 0.538]
  green_5:
    color: green
    position: [0.549, 0.382]
  green_6:
    color: green
    position: [1.152, 0.053]
bowls:
  bowl_1:
    center: [0.947, 0.081]
    radius: 0.068
  bowl_2:
    center: [1.009, 0.706]
    radius: 0.062
  bowl_3:
    center: [0.928, 0.551]
    radius: 0.058
  bowl_4:
    center: [0.785, 0.16]
    radius: 0.058
shapes:
- type: circle
  color: red
  center: [0.507, 0.174]
  radius: 0.11
- type: polygon
  color: blue
  vertices:
  - [0.946, 0.23]
  - [1.063, 0.406]
  - [0.852, 0.42]
- type: polygon
  color: green
  vertices:
  - [0.279, 0.395]
  - [0.425, 0.447]
  - [0.373, 0.593]
  - [0.227, 0.541]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 22.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.806, 1.194]
