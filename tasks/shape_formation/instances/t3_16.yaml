task: shape_formation
id: t3_16
tier: 3
seed: 7300017
reference: {answer: '[{"box": "red_3", "place": [0.2117, 0.1601]}, {"box": "blue_2", "place": [0.9034,
    0.1858]}, {"box": "blue_1", "place": [0.9763, 0.3386]}, {"box": "red_5", "place": [0.3397, 0.3183]},
    {"box": "blue_3", "place": [0.8725, 0.3522]}, {"box": "red_4", "place": [0.1431, 0.2656]}, {"box":
    "blue_5", "place": [0.8275, 0.2578]}, {"box": "red_1", "place": [0.3332, 0.1927]}, {"box": "red_2",
    "place": [0.2223, 0.3634]}, {"box": "blue_4", "place": [0.9953, 0.2357]}]', cost: 13.273638, lower_bound: 10.649246,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0105}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.695, 0.118]
  red_2:
    color: red
    position: [0.468, 0.592]
  red_3:
    color: red
    position: [0.474, 0.087]
  red_4:
    color: red
    position: [0.614, 0.326]
  red_5:
    color: red
    position: [1.084, 0.443]
  blue_1:
    color: blue
    position: [0.897, 0.639]
  blue_2:
    color: blue
    position: [0.115, 0.458]
  blue_3:
    color: blue
    position: [0.525, 0.577]
  blue_4:
    color: blue
    position: [0.123, 0.737]
  blue_5:
    color: blue
    position: [0.472, 0.517]
bowls:
  bowl_1:
    center: [0.566, 0.195]
    radius: 0.067
  bowl_2:
    center: [1.001, 0.157]
    radius: 0.053
  bowl_3:
    center: [0.343, 0.616]
    radius: 0.07
shapes:
- type: circle
  color: red
  center: [0.25, 0.26]
  radius: 0.107
- type: circle
  color: blue
  center: [0.915, 0.274]
  radius: 0.089
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
