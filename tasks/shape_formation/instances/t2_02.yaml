task: shape_formation
id: t2_02
tier: 2
seed: 7200003
reference: {answer: '[{"box": "red_1", "place": [0.5827, 0.3544]}, {"box": "blue_1", "place": [0.2136,
    0.5321]}, {"box": "blue_4", "place": [0.1261, 0.5684]}, {"box": "red_3", "place": [0.5064, 0.4473]},
    {"box": "red_2", "place": [0.6756, 0.4307]}, {"box": "blue_3", "place": [0.2499, 0.6196]}, {"box":
    "red_4", "place": [0.5993, 0.5236]}, {"box": "blue_2", "place": [0.1624, 0.6559]}]', cost: 11.059806,
  lower_bound: 7.91725, bound_method: 'each box off its outline moved once (2 handling + distance to its
    outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later empty
    leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0236}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.794, 0.273]
  red_2:
    color: red
    position: [1.081, 0.37]
  red_3:
    color: red
    position: [0.141, 0.24]
  red_4:
    color: red
    position: [1.121, 0.642]
  blue_1:
    color: blue
    position: [0.624, 0.348]
  blue_2:
    color: blue
    position: [1.149, 0.455]
  blue_3:
    color: blue
    position: [0.968, 0.395]
  blue_4:
    color: blue
    position: [0.094, 0.459]
bowls:
  bowl_1:
    center: [0.409, 0.178]
    radius: 0.043
  bowl_2:
    center: [0.558, 0.122]
    radius: 0.054
shapes:
- type: circle
  color: red
  center: [0.591, 0.439]
  radius: 0.085
- type: circle
  color: blue
  center: [0.188, 0.594]
  radius: 0.067
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
