task: shape_formation
id: t4_02
tier: 4
seed: 7400003
reference: {answer: '[{"box": "red_1", "place": [0.7449, 0.2878]}, {"box": "blue_6", "place": [0.629,
    0.3208]}, {"box": "blue_2", "place": [0.5064, 0.1801]}, {"box": "blue_3", "place": [0.425, 0.251]},
    {"box": "red_3", "place": [0.7946, 0.12]}, {"box": "blue_1", "place": [0.6085, 0.2148]}, {"box": "blue_4",
    "place": [0.5271, 0.286]}, {"box": "red_2", "place": [0.7088, 0.1859]}, {"box": "red_4", "place":
    [0.853, 0.285]}, {"box": "red_5", "place": [0.8837, 0.1813]}, {"box": "blue_5", "place": [0.5878,
    0.1092]}]', cost: 14.364774, lower_bound: 9.933921, bound_method: 'each box off its outline moved
    once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the least
    start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0239}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.703, 0.262]
  red_2:
    color: red
    position: [0.372, 0.401]
  red_3:
    color: red
    position: [0.164, 0.486]
  red_4:
    color: red
    position: [0.973, 0.774]
  red_5:
    color: red
    position: [0.993, 0.557]
  blue_1:
    color: blue
    position: [1.075, 0.369]
  blue_2:
    color: blue
    position: [0.922, 0.755]
  blue_3:
    color: blue
    position: [0.193, 0.384]
  blue_4:
    color: blue
    position: [0.464, 0.748]
  blue_5:
    color: blue
    position: [0.891, 0.047]
  blue_6:
    color: blue
    position: [0.911, 0.638]
bowls:
  bowl_1:
    center: [1.053, 0.65]
    radius: 0.055
  bowl_2:
    center: [0.151, 0.607]
    radius: 0.055
  bowl_3:
    center: [0.129, 0.169]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.797, 0.212]
  radius: 0.092
- type: polygon
  color: blue
  vertices:
  - [0.425, 0.251]
  - [0.588, 0.109]
  - [0.629, 0.321]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
