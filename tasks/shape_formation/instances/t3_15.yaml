task: shape_formation
id: t3_15
tier: 3
seed: 7300016
reference: {answer: '[{"box": "blue_4", "place": [0.5673, 0.5291]}, {"box": "blue_3", "place": [0.4465,
    0.4827]}, {"box": "blue_1", "place": [0.3652, 0.5832]}, {"box": "blue_2", "place": [0.4356, 0.6917]},
    {"box": "red_3", "place": [0.6304, 0.2541]}, {"box": "red_2", "place": [0.672, 0.1366]}, {"box": "blue_5",
    "place": [0.5605, 0.6582]}, {"box": "red_1", "place": [0.7292, 0.33]}, {"box": "red_5", "place": [0.8319,
    0.2594]}, {"box": "red_4", "place": [0.7965, 0.1399]}]', cost: 10.607425, lower_bound: 7.882372, bound_method: 'each
    box off its outline moved once (2 handling + distance to its outline band / v_max), plus home to the
    nearest box and the least start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt,
  seconds: 0.0191}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.757, 0.508]
  red_2:
    color: red
    position: [0.621, 0.183]
  red_3:
    color: red
    position: [0.281, 0.66]
  red_4:
    color: red
    position: [1.124, 0.361]
  red_5:
    color: red
    position: [1.057, 0.687]
  blue_1:
    color: blue
    position: [0.317, 0.534]
  blue_2:
    color: blue
    position: [0.099, 0.695]
  blue_3:
    color: blue
    position: [0.406, 0.488]
  blue_4:
    color: blue
    position: [0.694, 0.03]
  blue_5:
    color: blue
    position: [1.048, 0.281]
bowls:
  bowl_1:
    center: [0.231, 0.266]
    radius: 0.068
  bowl_2:
    center: [1.135, 0.553]
    radius: 0.045
  bowl_3:
    center: [0.514, 0.32]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.732, 0.224]
  radius: 0.106
- type: circle
  color: blue
  center: [0.475, 0.589]
  radius: 0.11
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
