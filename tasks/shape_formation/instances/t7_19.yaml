task: shape_formation
id: t7_19
tier: 7
seed: 7700022
reference: {answer: '[{"box": "yellow_2", "place": [0.9093, 0.291]}, {"box": "red_3", "place": [0.0921,
    0.5637]}, {"box": "green_5", "place": [0.4013, 0.2512]}, {"box": "yellow_3", "place": [0.788, 0.277]},
    {"box": "blue_5", "place": [0.7451, 0.5377]}, {"box": "blue_6", "place": [0.6992, 0.6349]}, {"box":
    "red_2", "place": [0.1587, 0.6459]}, {"box": "green_2", "place": [0.4842, 0.1727]}, {"box": "blue_2",
    "place": [0.6385, 0.5464]}, {"box": "blue_1", "place": [0.7908, 0.5928]}, {"box": "green_4", "place":
    [0.6527, 0.2708]}, {"box": "yellow_4", "place": [1.0307, 0.305]}, {"box": "red_5", "place": [0.2519,
    0.5024]}, {"box": "green_6", "place": [0.476, 0.3565]}, {"box": "red_4", "place": [0.1497, 0.475]},
    {"box": "blue_3", "place": [0.6631, 0.4792]}, {"box": "red_1", "place": [0.2575, 0.608]}, {"box":
    "green_3", "place": [0.5698, 0.3493]}, {"box": "blue_4", "place": [0.629, 0.6468]}, {"box": "yellow_1",
    "place": [1.152, 0.319]}, {"box": "green_1", "place": [0.578, 0.1655]}]', cost: 24.360739, lower_bound: 18.315541,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.006}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.159, 0.354]
  red_2:
    color: red
    position: [0.832, 0.601]
  red_3:
    color: red
    position: [0.895, 0.143]
  red_4:
    color: red
    position: [0.3, 0.356]
  red_5:
    color: red
    position: [1.059, 0.2]
  blue_1:
    color: blue
    position: [0.857, 0.463]
  blue_2:
    color: blue
    position: [0.371, 0.346]
  blue_3:
    color: blue
    position: [0.15, 0.057]
  blue_4:
    color: blue
    position: [0.531, 0.68]
  blue_5:
    color: blue
    position: [0.729, 0.421]
  blue_6:
    color: blue
    position: [0.641, 0.57]
  green_1:
    color: green
    position: [1.145, 0.152]
  green_2:
    color: green
    position: [0.098, 0.775]
  green_3:
    color: green
    position: [0.446, 0.63]
  green_4:
    color: green
    position: [0.889, 0.659]
  green_5:
    color: green
    position: [0.173, 0.565]
  green_6:
    color: green
    position: [0.277, 0.566]
  yellow_1:
    color: yellow
    position: [1.144, 0.763]
  yellow_2:
    color: yellow
    position: [0.477, 0.132]
  yellow_3:
    color: yellow
    position: [0.327, 0.155]
  yellow_4:
    color: yellow
    position: [0.901, 0.063]
bowls:
  bowl_1:
    center: [1.088, 0.591]
    radius: 0.05
  bowl_2:
    center: [0.706, 0.179]
    radius: 0.053
  bowl_3:
    center: [0.945, 0.405]
    radius: 0.057
  bowl_4:
    center: [0.51, 0.452]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [0.182, 0.559]
  radius: 0.09
- type: polygon
  color: blue
  vertices:
  - [0.646, 0.467]
  - [0.81, 0.584]
  - [0.627, 0.668]
- type: polygon
  color: green
  vertices:
  - [0.392, 0.238]
  - [0.55, 0.126]
  - [0.662, 0.284]
  - [0.504, 0.396]
- type: line
  color: yellow
  start: [0.788, 0.277]
  end: [1.152, 0.319]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
