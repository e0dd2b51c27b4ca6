task: shape_formation
id: t3_00
tier: 3
seed: 7300001
reference: {answer: '[{"box": "blue_5", "place": [0.8246, 0.2992]}, {"box": "blue_2", "place": [0.9272,
    0.3296]}, {"box": "blue_3", "place": [0.93, 0.4365]}, {"box": "red_2", "place": [0.336, 0.3884]},
    {"box": "red_3", "place": [0.2462, 0.3301]}, {"box": "blue_1", "place": [0.764, 0.3874]}, {"box":
    "red_4", "place": [0.3083, 0.4917]}, {"box": "blue_4", "place": [0.8292, 0.4723]}, {"box": "red_1",
    "place": [0.2014, 0.4973]}, {"box": "red_5", "place": [0.1631, 0.3974]}]', cost: 10.710311, lower_bound: 8.585789,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0125}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.029, 0.778]
  red_2:
    color: red
    position: [1.016, 0.361]
  red_3:
    color: red
    position: [0.579, 0.156]
  red_4:
    color: red
    position: [0.823, 0.696]
  red_5:
    color: red
    position: [0.098, 0.364]
  blue_1:
    color: blue
    position: [0.568, 0.449]
  blue_2:
    color: blue
    position: [0.86, 0.211]
  blue_3:
    color: blue
    position: [0.97, 0.42]
  blue_4:
    color: blue
    position: [0.369, 0.519]
  blue_5:
    color: blue
    position: [0.578, 0.03]
bowls:
  bowl_1:
    center: [0.646, 0.577]
    radius: 0.042
  bowl_2:
    center: [0.5, 0.242]
    radius: 0.046
  bowl_3:
    center: [0.569, 0.732]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.251, 0.421]
  radius: 0.091
- type: circle
  color: blue
  center: [0.855, 0.385]
  radius: 0.091
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
