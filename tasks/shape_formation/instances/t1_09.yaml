task: shape_formation
id: t1_09
tier: 1
seed: 7100010
reference: {answer: '[{"box": "blue_1", "place": [0.3516, 0.49]}, {"box": "blue_2", "place": [0.407, 0.586]},
    {"box": "red_1", "place": [0.5103, 0.1978]}, {"box": "red_2", "place": [0.5639, 0.1212]}, {"box":
    "blue_3", "place": [0.4624, 0.49]}, {"box": "red_3", "place": [0.4708, 0.113]}]', cost: 8.121305,
  lower_bound: 6.347179, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0224}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.614, 0.665]
  red_2:
    color: red
    position: [0.816, 0.529]
  red_3:
    color: red
    position: [0.542, 0.464]
  blue_1:
    color: blue
    position: [0.847, 0.216]
  blue_2:
    color: blue
    position: [0.773, 0.635]
  blue_3:
    color: blue
    position: [1.152, 0.206]
bowls:
  bowl_1:
    center: [0.788, 0.444]
    radius: 0.04
shapes:
- type: circle
  color: red
  center: [0.515, 0.144]
  radius: 0.054
- type: circle
  color: blue
  center: [0.407, 0.522]
  radius: 0.064
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
