task: shape_formation
id: t1_12
tier: 1
seed: 7100013
reference: {answer: '[{"box": "red_1", "place": [0.9304, 0.0892]}, {"box": "red_2", "place": [0.8836,
    0.1897]}, {"box": "blue_1", "place": [0.6769, 0.3719]}, {"box": "blue_2", "place": [0.5965, 0.4456]},
    {"box": "blue_3", "place": [0.7006, 0.4784]}, {"box": "red_3", "place": [0.994, 0.18]}]', cost: 8.340361,
  lower_bound: 6.523129, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0014}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.293, 0.056]
  red_2:
    color: red
    position: [0.562, 0.201]
  red_3:
    color: red
    position: [0.423, 0.46]
  blue_1:
    color: blue
    position: [0.361, 0.311]
  blue_2:
    color: blue
    position: [0.133, 0.545]
  blue_3:
    color: blue
    position: [0.342, 0.764]
bowls:
  bowl_1:
    center: [0.822, 0.118]
    radius: 0.06
shapes:
- type: circle
  color: red
  center: [0.936, 0.153]
  radius: 0.064
- type: circle
  color: blue
  center: [0.658, 0.432]
  radius: 0.063
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
