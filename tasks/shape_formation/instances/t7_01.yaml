task: shape_formation
id: t7_01
tier: 7
seed: 7700003
reference: {answer: '[{"box": "yellow_2", "place": [0.9293, 0.1463]}, {"box": "yellow_1", "place": [0.87,
    0.061]}, {"box": "green_2", "place": [0.6059, 0.1164]}, {"box": "green_1", "place": [0.595, 0.2199]},
    {"box": "green_3", "place": [0.4121, 0.2476]}, {"box": "red_5", "place": [0.8395, 0.5343]}, {"box":
    "blue_1", "place": [0.4382, 0.506]}, {"box": "blue_2", "place": [0.3241, 0.5385]}, {"box": "red_4",
    "place": [0.8818, 0.7334]}, {"box": "green_4", "place": [0.5301, 0.2883]}, {"box": "yellow_4", "place":
    [0.9887, 0.2317]}, {"box": "yellow_3", "place": [1.048, 0.317]}, {"box": "green_6", "place": [0.4879,
    0.0757]}, {"box": "blue_6", "place": [0.3485, 0.3421]}, {"box": "red_1", "place": [0.9646, 0.5475]},
    {"box": "red_3", "place": [0.9907, 0.6705]}, {"box": "blue_5", "place": [0.5063, 0.462]}, {"box":
    "blue_4", "place": [0.421, 0.3797]}, {"box": "green_5", "place": [0.423, 0.1441]}, {"box": "blue_3",
    "place": [0.32, 0.4573]}, {"box": "red_2", "place": [0.7883, 0.6492]}]', cost: 21.554812, lower_bound: 16.982612,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0505}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.066, 0.072]
  red_2:
    color: red
    position: [0.143, 0.571]
  red_3:
    color: red
    position: [1.158, 0.649]
  red_4:
    color: red
    position: [0.327, 0.718]
  red_5:
    color: red
    position: [0.338, 0.301]
  blue_1:
    color: blue
    position: [0.58, 0.551]
  blue_2:
    color: blue
    position: [0.277, 0.734]
  blue_3:
    color: blue
    position: [0.419, 0.207]
  blue_4:
    color: blue
    position: [0.465, 0.374]
  blue_5:
    color: blue
    position: [0.89, 0.651]
  blue_6:
    color: blue
    position: [0.405, 0.044]
  green_1:
    color: green
    position: [0.642, 0.275]
  green_2:
    color: green
    position: [1.057, 0.215]
  green_3:
    color: green
    position: [0.562, 0.367]
  green_4:
    color: green
    position: [1.007, 0.754]
  green_5:
    color: green
    position: [0.208, 0.183]
  green_6:
    color: green
    position: [1.082, 0.378]
  yellow_1:
    color: yellow
    position: [0.828, 0.069]
  yellow_2:
    color: yellow
    position: [0.595, 0.161]
  yellow_3:
    color: yellow
    position: [1.151, 0.255]
  yellow_4:
    color: yellow
    position: [0.751, 0.29]
bowls:
  bowl_1:
    center: [0.169, 0.284]
    radius: 0.064
  bowl_2:
    center: [0.53, 0.669]
    radius: 0.065
  bowl_3:
    center: [0.752, 0.515]
    radius: 0.062
  bowl_4:
    center: [1.129, 0.085]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.893, 0.627]
  radius: 0.107
- type: polygon
  color: blue
  vertices:
  - [0.298, 0.546]
  - [0.355, 0.316]
  - [0.526, 0.481]
- type: polygon
  color: green
  vertices:
  - [0.628, 0.124]
  - [0.567, 0.301]
  - [0.39, 0.24]
  - [0.451, 0.063]
- type: line
  color: yellow
  start: [0.87, 0.061]
  end: [1.048, 0.317]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
