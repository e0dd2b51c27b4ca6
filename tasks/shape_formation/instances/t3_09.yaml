task: shape_formation
id: t3_09
tier: 3
seed: 7300010
reference: {answer: '[{"box": "blue_1", "place": [0.5168, 0.0963]}, {"box": "red_4", "place": [0.2698,
    0.6341]}, {"box": "red_2", "place": [0.322, 0.5381]}, {"box": "red_3", "place": [0.4437, 0.6664]},
    {"box": "red_5", "place": [0.3451, 0.7134]}, {"box": "blue_5", "place": [0.4535, 0.2492]}, {"box":
    "red_1", "place": [0.4295, 0.558]}, {"box": "blue_3", "place": [0.5555, 0.2572]}, {"box": "blue_4",
    "place": [0.5946, 0.1627]}, {"box": "blue_2", "place": [0.4296, 0.1497]}]', cost: 13.6545, lower_bound: 9.621774,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0151}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.777, 0.361]
  red_2:
    color: red
    position: [0.34, 0.44]
  red_3:
    color: red
    position: [0.952, 0.381]
  red_4:
    color: red
    position: [0.293, 0.177]
  red_5:
    color: red
    position: [0.88, 0.692]
  blue_1:
    color: blue
    position: [0.663, 0.075]
  blue_2:
    color: blue
    position: [1.091, 0.464]
  blue_3:
    color: blue
    position: [1.032, 0.533]
  blue_4:
    color: blue
    position: [0.86, 0.259]
  blue_5:
    color: blue
    position: [1.044, 0.632]
bowls:
  bowl_1:
    center: [1.148, 0.362]
    radius: 0.048
  bowl_2:
    center: [0.168, 0.18]
    radius: 0.067
  bowl_3:
    center: [0.199, 0.51]
    radius: 0.044
shapes:
- type: circle
  color: red
  center: [0.362, 0.622]
  radius: 0.093
- type: circle
  color: blue
  center: [0.51, 0.183]
  radius: 0.087
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
