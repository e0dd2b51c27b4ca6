task: shape_formation
id: t1_02
tier: 1
seed: 7100003
reference: {answer: '[{"box": "red_2", "place": [0.839, 0.6386]}, {"box": "red_1", "place": [0.9215, 0.7018]},
    {"box": "blue_1", "place": [0.1105, 0.2981]}, {"box": "red_3", "place": [0.8255, 0.7416]}, {"box":
    "blue_3", "place": [0.1561, 0.3856]}, {"box": "blue_2", "place": [0.0574, 0.3813]}]', cost: 8.724598,
  lower_bound: 6.782862, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.018}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.168, 0.167]
  red_2:
    color: red
    position: [0.77, 0.096]
  red_3:
    color: red
    position: [0.42, 0.297]
  blue_1:
    color: blue
    position: [1.037, 0.371]
  blue_2:
    color: blue
    position: [0.39, 0.598]
  blue_3:
    color: blue
    position: [0.908, 0.742]
bowls:
  bowl_1:
    center: [0.592, 0.213]
    radius: 0.055
shapes:
- type: circle
  color: red
  center: [0.862, 0.694]
  radius: 0.06
- type: circle
  color: blue
  center: [0.108, 0.355]
  radius: 0.057
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
