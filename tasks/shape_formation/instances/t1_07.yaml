task: shape_formation
id: t1_07
tier: 1
seed: 7100008
reference: {answer: '[{"box": "blue_2", "place": [0.8431, 0.3071]}, {"box": "red_2", "place": [0.193,
    0.545]}, {"box": "red_3", "place": [0.2888, 0.5897]}, {"box": "red_1", "place": [0.2022, 0.6503]},
    {"box": "blue_1", "place": [0.7511, 0.3657]}, {"box": "blue_3", "place": [0.8478, 0.4161]}]', cost: 7.649947,
  lower_bound: 5.68479, bound_method: 'each box off its outline moved once (2 handling + distance to its
    outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later empty
    leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0224}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.091, 0.711]
  red_2:
    color: red
    position: [0.061, 0.446]
  red_3:
    color: red
    position: [0.147, 0.556]
  blue_1:
    color: blue
    position: [0.163, 0.474]
  blue_2:
    color: blue
    position: [0.081, 0.336]
  blue_3:
    color: blue
    position: [0.451, 0.731]
bowls:
  bowl_1:
    center: [0.498, 0.37]
    radius: 0.067
shapes:
- type: circle
  color: red
  center: [0.228, 0.595]
  radius: 0.061
- type: circle
  color: blue
  center: [0.814, 0.363]
  radius: 0.063
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
