task: shape_formation
id: t4_18
tier: 4
seed: 7400019
reference: {answer: '[{"box": "blue_6", "place": [0.6089, 0.136]}, {"box": "red_3", "place": [0.4153,
    0.2931]}, {"box": "red_1", "place": [0.3199, 0.2676]}, {"box": "red_2", "place": [0.2661, 0.3504]},
    {"box": "red_4", "place": [0.3283, 0.4271]}, {"box": "blue_2", "place": [0.506, 0.129]}, {"box": "red_5",
    "place": [0.4204, 0.3917]}, {"box": "blue_1", "place": [0.597, 0.3139]}, {"box": "blue_5", "place":
    [0.5515, 0.2215]}, {"box": "blue_4", "place": [0.6546, 0.2284]}, {"box": "blue_3", "place": [0.7118,
    0.143]}]', cost: 11.046162, lower_bound: 8.189498, bound_method: 'each box off its outline moved once
    (2 handling + distance to its outline band / v_max), plus home to the nearest box and the least start-to-outline
    gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0237}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.279, 0.28]
  red_2:
    color: red
    position: [0.053, 0.328]
  red_3:
    color: red
    position: [0.616, 0.183]
  red_4:
    color: red
    position: [0.215, 0.373]
  red_5:
    color: red
    position: [0.769, 0.354]
  blue_1:
    color: blue
    position: [0.701, 0.668]
  blue_2:
    color: blue
    position: [0.175, 0.323]
  blue_3:
    color: blue
    position: [1.145, 0.358]
  blue_4:
    color: blue
    position: [0.697, 0.303]
  blue_5:
    color: blue
    position: [0.795, 0.498]
  blue_6:
    color: blue
    position: [0.85, 0.06]
bowls:
  bowl_1:
    center: [0.983, 0.057]
    radius: 0.048
  bowl_2:
    center: [0.59, 0.518]
    radius: 0.057
  bowl_3:
    center: [0.931, 0.54]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.35, 0.346]
  radius: 0.084
- type: polygon
  color: blue
  vertices:
  - [0.506, 0.129]
  - [0.712, 0.143]
  - [0.597, 0.314]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
