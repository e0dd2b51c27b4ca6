task: shape_formation
id: t4_04
tier: 4
seed: 7400005
reference: {answer: '[{"box": "red_4", "place": [0.5889188956318063, 0.47338779840682677]}, {"box": "red_1",
    "place": [0.6898184631183872, 0.47973586112128214]}, {"box": "red_5", "place": [0.7149607777863896,
    0.5776587115308823]}, {"box": "blue_3", "place": [0.20266776845144452, 0.5007239265821654]}, {"box":
    "red_3", "place": [0.5517018481429378, 0.5673873302961776]}, {"box": "blue_4", "place": [0.20803287653602748,
    0.6098116006473167]}, {"box": "red_2", "place": [0.629600015320479, 0.6318302986448314]}, {"box":
    "blue_2", "place": [0.2871989524988369, 0.5371591891624599]}, {"box": "blue_1", "place": [0.10024252440467676,
    0.4682476296892878]}, {"box": "blue_6", "place": [0.11112110719954904, 0.5593709045086234]}, {"box":
    "blue_5", "place": [0.13458900408793686, 0.6642274650737604]}]', cost: 14.578368, lower_bound: 13.687885,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3452}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.722, 0.125]
  red_2:
    color: red
    position: [0.558, 0.108]
  red_3:
    color: red
    position: [0.347, 0.246]
  red_4:
    color: red
    position: [0.541, 0.043]
  red_5:
    color: red
    position: [1.168, 0.145]
  blue_1:
    color: blue
    position: [0.894, 0.036]
  blue_2:
    color: blue
    position: [0.839, 0.409]
  blue_3:
    color: blue
    position: [1.121, 0.331]
  blue_4:
    color: blue
    position: [0.515, 0.687]
  blue_5:
    color: blue
    position: [0.093, 0.749]
  blue_6:
    color: blue
    position: [0.144, 0.532]
bowls:
  bowl_1:
    center: [0.95, 0.292]
    radius: 0.048
  bowl_2:
    center: [0.895, 0.577]
    radius: 0.055
  bowl_3:
    center: [0.858, 0.156]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.635, 0.546]
  radius: 0.086
- type: polygon
  color: blue
  vertices:
  - [0.09, 0.465]
  - [0.295, 0.53]
  - [0.137, 0.675]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 17.5
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.813, 1.187]
