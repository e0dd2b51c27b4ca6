task: shape_formation
id: t4_13
tier: 4
seed: 7400014
reference: {answer: '[{"box": "blue_3", "place": [0.4645, 0.576]}, {"box": "red_4", "place": [0.982, 0.1805]},
    {"box": "blue_1", "place": [0.624, 0.705]}, {"box": "red_1", "place": [1.042, 0.365]}, {"box": "red_5",
    "place": [1.139, 0.2945]}, {"box": "blue_4", "place": [0.5815, 0.5945]}, {"box": "blue_2", "place":
    [0.507, 0.6865]}, {"box": "red_2", "place": [1.102, 0.1805]}, {"box": "blue_6", "place": [0.539, 0.484]},
    {"box": "blue_5", "place": [0.3901, 0.668]}, {"box": "red_3", "place": [0.945, 0.2945]}]', cost: 14.83256,
  lower_bound: 11.601732, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0099}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.726, 0.731]
  red_2:
    color: red
    position: [0.325, 0.502]
  red_3:
    color: red
    position: [0.062, 0.746]
  red_4:
    color: red
    position: [0.302, 0.448]
  red_5:
    color: red
    position: [1.1, 0.541]
  blue_1:
    color: blue
    position: [0.86, 0.636]
  blue_2:
    color: blue
    position: [0.546, 0.295]
  blue_3:
    color: blue
    position: [0.255, 0.113]
  blue_4:
    color: blue
    position: [0.853, 0.348]
  blue_5:
    color: blue
    position: [0.033, 0.192]
  blue_6:
    color: blue
    position: [0.586, 0.182]
bowls:
  bowl_1:
    center: [0.986, 0.643]
    radius: 0.05
  bowl_2:
    center: [0.735, 0.401]
    radius: 0.052
  bowl_3:
    center: [0.301, 0.266]
    radius: 0.043
shapes:
- type: circle
  color: red
  center: [1.042, 0.263]
  radius: 0.102
- type: polygon
  color: blue
  vertices:
  - [0.539, 0.484]
  - [0.624, 0.705]
  - [0.39, 0.668]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
