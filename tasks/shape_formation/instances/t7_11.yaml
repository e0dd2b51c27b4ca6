task: shape_formation
id: t7_11
tier: 7
seed: 7700013
reference: {answer: '[{"box": "red_5", "place": [0.7588, 0.4228]}, {"box": "red_3", "place": [0.8519,
    0.403]}, {"box": "blue_4", "place": [0.3837, 0.3505]}, {"box": "green_5", "place": [0.2216, 0.5556]},
    {"box": "green_2", "place": [0.1344, 0.6924]}, {"box": "blue_1", "place": [0.2072, 0.3271]}, {"box":
    "red_4", "place": [0.7489, 0.5175]}, {"box": "blue_5", "place": [0.3216, 0.4507]}, {"box": "yellow_4",
    "place": [0.6443, 0.3487]}, {"box": "blue_6", "place": [0.3709, 0.2903]}, {"box": "blue_3", "place":
    [0.253, 0.2863]}, {"box": "green_6", "place": [0.0722, 0.6178]}, {"box": "green_4", "place": [0.1469,
    0.5431]}, {"box": "blue_2", "place": [0.2631, 0.4309]}, {"box": "yellow_1", "place": [0.663, 0.24]},
    {"box": "green_3", "place": [0.2838, 0.6302]}, {"box": "yellow_3", "place": [0.607, 0.566]}, {"box":
    "red_1", "place": [0.8358, 0.5562]}, {"box": "red_2", "place": [0.8996, 0.4855]}, {"box": "yellow_2",
    "place": [0.6257, 0.4573]}, {"box": "green_1", "place": [0.2091, 0.7049]}]', cost: 22.727788, lower_bound: 17.035172,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0266}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.988, 0.723]
  red_2:
    color: red
    position: [1.041, 0.613]
  red_3:
    color: red
    position: [1.16, 0.435]
  red_4:
    color: red
    position: [0.378, 0.274]
  red_5:
    color: red
    position: [0.661, 0.161]
  blue_1:
    color: blue
    position: [0.065, 0.441]
  blue_2:
    color: blue
    position: [0.244, 0.515]
  blue_3:
    color: blue
    position: [0.408, 0.03]
  blue_4:
    color: blue
    position: [0.959, 0.294]
  blue_5:
    color: blue
    position: [0.857, 0.708]
  blue_6:
    color: blue
    position: [0.753, 0.291]
  green_1:
    color: green
    position: [0.637, 0.691]
  green_2:
    color: green
    position: [0.301, 0.504]
  green_3:
    color: green
    position: [0.897, 0.064]
  green_4:
    color: green
    position: [0.176, 0.403]
  green_5:
    color: green
    position: [0.362, 0.42]
  green_6:
    color: green
    position: [0.141, 0.168]
  yellow_1:
    color: yellow
    position: [0.456, 0.026]
  yellow_2:
    color: yellow
    position: [1.167, 0.568]
  yellow_3:
    color: yellow
    position: [0.631, 0.76]
  yellow_4:
    color: yellow
    position: [0.4, 0.159]
bowls:
  bowl_1:
    center: [0.95, 0.193]
    radius: 0.046
  bowl_2:
    center: [0.816, 0.47]
    radius: 0.042
  bowl_3:
    center: [0.197, 0.095]
    radius: 0.047
  bowl_4:
    center: [0.925, 0.579]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.819, 0.477]
  radius: 0.081
- type: polygon
  color: blue
  vertices:
  - [0.42, 0.292]
  - [0.296, 0.492]
  - [0.184, 0.284]
- type: polygon
  color: green
  vertices:
  - [0.29, 0.624]
  - [0.178, 0.736]
  - [0.066, 0.624]
  - [0.178, 0.512]
- type: line
  color: yellow
  start: [0.663, 0.24]
  end: [0.607, 0.566]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
