task: shape_formation
id: t5_04
tier: 5
seed: 7500005
reference: {answer: '[{"box": "red_3", "place": [0.3726, 0.4695]}, {"box": "red_4", "place": [0.4934,
    0.6357]}, {"box": "blue_1", "place": [0.1687, 0.729]}, {"box": "blue_4", "place": [0.092, 0.6923]},
    {"box": "blue_6", "place": [0.052, 0.579]}, {"box": "green_1", "place": [0.862, 0.192]}, {"box": "blue_2",
    "place": [0.242, 0.5757]}, {"box": "blue_5", "place": [0.1653, 0.539]}, {"box": "green_2", "place":
    [0.9207, 0.2767]}, {"box": "green_3", "place": [0.9793, 0.3613]}, {"box": "green_4", "place": [1.038,
    0.446]}, {"box": "red_2", "place": [0.568, 0.533]}, {"box": "red_5", "place": [0.4934, 0.4303]}, {"box":
    "red_1", "place": [0.3726, 0.5965]}, {"box": "blue_3", "place": [0.282, 0.689]}]', cost: 17.673575,
  lower_bound: 13.799177, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0238}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.594, 0.409]
  red_2:
    color: red
    position: [1.146, 0.386]
  red_3:
    color: red
    position: [0.597, 0.133]
  red_4:
    color: red
    position: [0.759, 0.707]
  red_5:
    color: red
    position: [0.638, 0.323]
  blue_1:
    color: blue
    position: [0.723, 0.771]
  blue_2:
    color: blue
    position: [0.715, 0.34]
  blue_3:
    color: blue
    position: [0.916, 0.721]
  blue_4:
    color: blue
    position: [0.164, 0.643]
  blue_5:
    color: blue
    position: [0.485, 0.148]
  blue_6:
    color: blue
    position: [0.204, 0.352]
  green_1:
    color: green
    position: [0.063, 0.211]
  green_2:
    color: green
    position: [0.322, 0.356]
  green_3:
    color: green
    position: [0.804, 0.533]
  green_4:
    color: green
    position: [1.14, 0.472]
bowls:
  bowl_1:
    center: [0.561, 0.6]
    radius: 0.041
  bowl_2:
    center: [1.031, 0.21]
    radius: 0.048
  bowl_3:
    center: [0.366, 0.098]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.46, 0.533]
  radius: 0.108
- type: polygon
  color: blue
  vertices:
  - [0.222, 0.519]
  - [0.282, 0.689]
  - [0.112, 0.749]
  - [0.052, 0.579]
- type: line
  color: green
  start: [1.038, 0.446]
  end: [0.862, 0.192]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
