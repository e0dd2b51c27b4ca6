task: shape_formation
id: t7_14
tier: 7
seed: 7700016
reference: {answer: '[{"box": "blue_5", "place": [0.4552, 0.3923]}, {"box": "blue_4", "place": [0.4026,
    0.4793]}, {"box": "blue_6", "place": [0.554, 0.571]}, {"box": "green_3", "place": [0.26, 0.562]},
    {"box": "green_6", "place": [0.1627, 0.5313]}, {"box": "green_2", "place": [0.1293, 0.4673]}, {"box":
    "blue_3", "place": [0.3501, 0.5668]}, {"box": "blue_1", "place": [0.4519, 0.569]}, {"box": "yellow_3",
    "place": [0.685, 0.529]}, {"box": "red_1", "place": [0.7893, 0.4406]}, {"box": "red_5", "place": [0.9349,
    0.3847]}, {"box": "yellow_1", "place": [0.619, 0.4203]}, {"box": "blue_2", "place": [0.5046, 0.4816]},
    {"box": "green_4", "place": [0.2907, 0.4647]}, {"box": "red_4", "place": [0.7842, 0.3443]}, {"box":
    "green_1", "place": [0.2573, 0.4007]}, {"box": "green_5", "place": [0.16, 0.37]}, {"box": "yellow_4",
    "place": [0.487, 0.203]}, {"box": "yellow_2", "place": [0.553, 0.3117]}, {"box": "red_3", "place":
    [0.8824, 0.4656]}, {"box": "red_2", "place": [0.8742, 0.3098]}]', cost: 21.086373, lower_bound: 15.655381,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0524}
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
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
