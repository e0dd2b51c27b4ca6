task: shape_formation
id: t2_14
tier: 2
seed: 7200015
reference: {answer: '[{"box": "red_3", "place": [0.3201, 0.1006]}, {"box": "red_2", "place": [0.2466,
    0.0479]}, {"box": "red_1", "place": [0.1939, 0.1214]}, {"box": "blue_3", "place": [0.245, 0.6695]},
    {"box": "red_4", "place": [0.2674, 0.1741]}, {"box": "blue_2", "place": [0.3225, 0.597]}, {"box":
    "blue_4", "place": [0.395, 0.6745]}, {"box": "blue_1", "place": [0.3175, 0.747]}]', cost: 10.036885,
  lower_bound: 7.532213, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0149}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.11, 0.24]
  red_2:
    color: red
    position: [0.669, 0.168]
  red_3:
    color: red
    position: [1.031, 0.397]
  red_4:
    color: red
    position: [0.912, 0.596]
  blue_1:
    color: blue
    position: [0.492, 0.64]
  blue_2:
    color: blue
    position: [0.47, 0.186]
  blue_3:
    color: blue
    position: [0.273, 0.225]
  blue_4:
    color: blue
    position: [0.616, 0.567]
bowls:
  bowl_1:
    center: [0.103, 0.685]
    radius: 0.061
  bowl_2:
    center: [0.741, 0.1]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.257, 0.111]
  radius: 0.064
- type: circle
  color: blue
  center: [0.32, 0.672]
  radius: 0.075
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
