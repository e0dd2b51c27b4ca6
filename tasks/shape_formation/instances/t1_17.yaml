task: shape_formation
id: t1_17
tier: 1
seed: 7100018
reference: {answer: '[{"box": "blue_2", "place": [0.4025, 0.4611]}, {"box": "blue_3", "place": [0.323,
    0.507]}, {"box": "red_3", "place": [0.7415, 0.4749]}, {"box": "red_1", "place": [0.8295, 0.5424]},
    {"box": "blue_1", "place": [0.4025, 0.5529]}, {"box": "red_2", "place": [0.727, 0.5848]}]', cost: 6.164816,
  lower_bound: 5.100499, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0146}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.808, 0.501]
  red_2:
    color: red
    position: [0.43, 0.71]
  red_3:
    color: red
    position: [0.303, 0.443]
  blue_1:
    color: blue
    position: [1.094, 0.77]
  blue_2:
    color: blue
    position: [0.444, 0.295]
  blue_3:
    color: blue
    position: [0.231, 0.289]
bowls:
  bowl_1:
    center: [0.386, 0.154]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.766, 0.534]
  radius: 0.064
- type: circle
  color: blue
  center: [0.376, 0.507]
  radius: 0.053
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
