task: shape_formation
id: t2_00
tier: 2
seed: 7200001
reference: {answer: '[{"box": "blue_3", "place": [0.3176, 0.4608]}, {"box": "blue_2", "place": [0.2124,
    0.5532]}, {"box": "blue_4", "place": [0.3112, 0.5596]}, {"box": "red_1", "place": [0.1297, 0.1657]},
    {"box": "red_4", "place": [0.2683, 0.1083]}, {"box": "blue_1", "place": [0.2188, 0.4544]}, {"box":
    "red_2", "place": [0.2277, 0.2063]}, {"box": "red_3", "place": [0.1703, 0.0677]}]', cost: 14.198822,
  lower_bound: 10.526846, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0018}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.505, 0.531]
  red_2:
    color: red
    position: [0.714, 0.558]
  red_3:
    color: red
    position: [1.025, 0.304]
  red_4:
    color: red
    position: [1.168, 0.406]
  blue_1:
    color: blue
    position: [1.119, 0.103]
  blue_2:
    color: blue
    position: [0.83, 0.648]
  blue_3:
    color: blue
    position: [1.018, 0.211]
  blue_4:
    color: blue
    position: [0.496, 0.578]
bowls:
  bowl_1:
    center: [0.317, 0.367]
    radius: 0.069
  bowl_2:
    center: [0.802, 0.236]
    radius: 0.05
shapes:
- type: circle
  color: red
  center: [0.199, 0.137]
  radius: 0.075
- type: circle
  color: blue
  center: [0.265, 0.507]
  radius: 0.07
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
