task: shape_formation
id: t7_15
tier: 7
seed: 7700016
reference: {answer: '[{"box": "red_4", "place": [0.7811428522364032, 0.34949619872365933]}, {"box": "blue_6",
    "place": [0.5437907007198677, 0.5707998176611738]}, {"box": "green_3", "place": [0.2502666666666667,
    0.5589333333333334]}, {"box": "green_6", "place": [0.1529333333333333, 0.5282666666666667]}, {"box":
    "green_2", "place": [0.13240000000000002, 0.45759999999999995]}, {"box": "blue_3", "place": [0.3553493579794037,
    0.5580844033676604]}, {"box": "blue_1", "place": [0.44169770791854446, 0.5687979942729126]}, {"box":
    "yellow_3", "place": [0.685, 0.529]}, {"box": "red_1", "place": [0.7932245725514443, 0.4451328626861525]},
    {"box": "red_2", "place": [0.8683652677960294, 0.3084524454402475]}, {"box": "yellow_2", "place":
    [0.553, 0.31166666666666665]}, {"box": "blue_4", "place": [0.4078858658136146, 0.47052355697730897]},
    {"box": "green_1", "place": [0.2670666666666667, 0.40373333333333333]}, {"box": "green_5", "place":
    [0.16973333333333335, 0.37306666666666666]}, {"box": "yellow_4", "place": [0.487, 0.203]}, {"box":
    "blue_5", "place": [0.46010078034265167, 0.40122262304378437]}, {"box": "red_3", "place": [0.887913901908336,
    0.4631958183022136]}, {"box": "red_5", "place": [0.9343534055077871, 0.3787226748477271]}, {"box":
    "yellow_1", "place": [0.619, 0.42033333333333334]}, {"box": "blue_2", "place": [0.5095214222675719,
    0.4905791372312662]}, {"box": "green_4", "place": [0.28759999999999997, 0.47440000000000004]}]', cost: 21.051958,
  lower_bound: 19.110029, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 2.9525}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.804, 0.514]
  red_2:
    color: red
    position: [1.074, 0.468]
  red_3:
    color: red
    position: [1.053, 0.684]
  red_4:
    color: red
    position: [0.561, 0.336]
  red_5:
    color: red
    position: [0.981, 0.43]
  blue_1:
    color: blue
    position: [0.665, 0.713]
  blue_2:
    color: blue
    position: [0.645, 0.466]
  blue_3:
    color: blue
    position: [0.041, 0.327]
  blue_4:
    color: blue
    position: [0.633, 0.401]
  blue_5:
    color: blue
    position: [0.426, 0.219]
  blue_6:
    color: blue
    position: [0.77, 0.651]
  green_1:
    color: green
    position: [0.935, 0.636]
  green_2:
    color: green
    position: [0.177, 0.461]
  green_3:
    color: green
    position: [0.694, 0.626]
  green_4:
    color: green
    position: [0.617, 0.547]
  green_5:
    color: green
    position: [0.142, 0.088]
  green_6:
    color: green
    position: [0.169, 0.581]
  yellow_1:
    color: yellow
    position: [1.128, 0.333]
  yellow_2:
    color: yellow
    position: [0.703, 0.109]
  yellow_3:
    color: yellow
    position: [0.644, 0.762]
  yellow_4:
    color: yellow
    position: [0.039, 0.148]
bowls:
  bowl_1:
    center: [0.837, 0.71]
    radius: 0.053
  bowl_2:
    center: [0.266, 0.046]
    radius: 0.044
  bowl_3:
    center: [0.278, 0.285]
    radius: 0.04
  bowl_4:
    center: [0.253, 0.654]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.853, 0.389]
  radius: 0.082
- type: polygon
  color: blue
  vertices:
  - [0.554, 0.571]
  - [0.35, 0.567]
  - [0.455, 0.392]
- type: polygon
  color: green
  vertices:
  - [0.16, 0.37]
  - [0.306, 0.416]
  - [0.26, 0.562]
  - [0.114, 0.516]
- type: line
  color: yellow
  start: [0.487, 0.203]
  end: [0.685, 0.529]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.804, 1.196]
