task: shape_formation
id: t1_10
tier: 1
seed: 7100011
reference: {answer: '[{"box": "red_2", "place": [0.7358, 0.6168]}, {"box": "blue_3", "place": [0.1425,
    0.6258]}, {"box": "red_3", "place": [0.627, 0.646]}, {"box": "red_1", "place": [0.6562, 0.5372]},
    {"box": "blue_1", "place": [0.1886, 0.5269]}, {"box": "blue_2", "place": [0.0799, 0.5364]}]', cost: 7.589942,
  lower_bound: 6.345382, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0023}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.545, 0.13]
  red_2:
    color: red
    position: [0.725, 0.054]
  red_3:
    color: red
    position: [0.127, 0.409]
  blue_1:
    color: blue
    position: [0.678, 0.402]
  blue_2:
    color: blue
    position: [0.36, 0.46]
  blue_3:
    color: blue
    position: [0.959, 0.535]
bowls:
  bowl_1:
    center: [1.042, 0.327]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [0.673, 0.6]
  radius: 0.065
- type: circle
  color: blue
  center: [0.137, 0.563]
  radius: 0.063
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
