task: shape_formation
id: t2_06
tier: 2
seed: 7200007
reference: {answer: '[{"box": "blue_3", "place": [0.9242, 0.2133]}, {"box": "blue_4", "place": [0.8567,
    0.1122]}, {"box": "red_1", "place": [0.8731, 0.4389]}, {"box": "red_3", "place": [0.9081, 0.5421]},
    {"box": "red_4", "place": [0.8049, 0.5771]}, {"box": "red_2", "place": [0.7699, 0.4739]}, {"box":
    "blue_2", "place": [0.9578, 0.0447]}, {"box": "blue_1", "place": [1.0253, 0.1458]}]', cost: 9.587674,
  lower_bound: 7.139, bound_method: 'each box off its outline moved once (2 handling + distance to its
    outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later empty
    leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0388}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.754, 0.055]
  red_2:
    color: red
    position: [0.572, 0.451]
  red_3:
    color: red
    position: [0.374, 0.432]
  red_4:
    color: red
    position: [0.717, 0.603]
  blue_1:
    color: blue
    position: [1.148, 0.188]
  blue_2:
    color: blue
    position: [0.194, 0.116]
  blue_3:
    color: blue
    position: [0.251, 0.171]
  blue_4:
    color: blue
    position: [0.708, 0.104]
bowls:
  bowl_1:
    center: [0.896, 0.675]
    radius: 0.041
  bowl_2:
    center: [0.616, 0.549]
    radius: 0.047
shapes:
- type: circle
  color: red
  center: [0.839, 0.508]
  radius: 0.077
- type: circle
  color: blue
  center: [0.941, 0.129]
  radius: 0.086
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
