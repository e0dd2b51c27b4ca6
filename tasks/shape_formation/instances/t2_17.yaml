task: shape_formation
id: t2_17
tier: 2
seed: 7200018
reference: {answer: '[{"box": "blue_4", "place": [0.5748, 0.5865]}, {"box": "red_1", "place": [0.9502,
    0.5316]}, {"box": "blue_1", "place": [0.5395, 0.7028]}, {"box": "red_4", "place": [0.7738, 0.5084]},
    {"box": "red_3", "place": [0.8736, 0.4318]}, {"box": "blue_2", "place": [0.4585, 0.5512]}, {"box":
    "blue_3", "place": [0.4232, 0.6675]}, {"box": "red_2", "place": [0.8504, 0.6082]}]', cost: 11.090818,
  lower_bound: 8.701054, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0019}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.304, 0.649]
  red_2:
    color: red
    position: [0.2, 0.77]
  red_3:
    color: red
    position: [0.035, 0.32]
  red_4:
    color: red
    position: [0.239, 0.567]
  blue_1:
    color: blue
    position: [1.081, 0.727]
  blue_2:
    color: blue
    position: [0.465, 0.191]
  blue_3:
    color: blue
    position: [0.18, 0.635]
  blue_4:
    color: blue
    position: [0.675, 0.143]
bowls:
  bowl_1:
    center: [0.623, 0.499]
    radius: 0.069
  bowl_2:
    center: [0.984, 0.181]
    radius: 0.046
shapes:
- type: circle
  color: red
  center: [0.862, 0.52]
  radius: 0.089
- type: circle
  color: blue
  center: [0.499, 0.627]
  radius: 0.086
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
