task: shape_formation
id: t3_05
tier: 3
seed: 7300006
reference: {answer: '[{"box": "red_2", "place": [0.9811, 0.3913]}, {"box": "red_3", "place": [0.9989,
    0.4872]}, {"box": "blue_1", "place": [0.528, 0.3065]}, {"box": "blue_3", "place": [0.6257, 0.25]},
    {"box": "blue_5", "place": [0.4441, 0.231]}, {"box": "blue_2", "place": [0.49, 0.1279]}, {"box": "red_5",
    "place": [1.0668, 0.3447]}, {"box": "blue_4", "place": [0.6022, 0.1397]}, {"box": "red_4", "place":
    [1.0956, 0.4999]}, {"box": "red_1", "place": [1.1376, 0.4119]}]', cost: 13.342446, lower_bound: 9.366012,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0078}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.149, 0.452]
  red_2:
    color: red
    position: [0.314, 0.324]
  red_3:
    color: red
    position: [0.765, 0.513]
  red_4:
    color: red
    position: [0.048, 0.716]
  red_5:
    color: red
    position: [0.23, 0.185]
  blue_1:
    color: blue
    position: [0.346, 0.662]
  blue_2:
    color: blue
    position: [0.118, 0.382]
  blue_3:
    color: blue
    position: [0.48, 0.509]
  blue_4:
    color: blue
    position: [0.896, 0.072]
  blue_5:
    color: blue
    position: [0.386, 0.512]
bowls:
  bowl_1:
    center: [0.746, 0.194]
    radius: 0.061
  bowl_2:
    center: [0.323, 0.21]
    radius: 0.049
  bowl_3:
    center: [0.904, 0.569]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [1.056, 0.427]
  radius: 0.083
- type: circle
  color: blue
  center: [0.538, 0.211]
  radius: 0.096
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
