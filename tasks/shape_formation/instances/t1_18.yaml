task: shape_formation
id: t1_18
tier: 1
seed: 7100019
reference: {answer: '[{"box": "blue_3", "place": [0.3326, 0.1985]}, {"box": "red_2", "place": [0.1667,
    0.5812]}, {"box": "red_1", "place": [0.2062, 0.666]}, {"box": "red_3", "place": [0.1131, 0.6578]},
    {"box": "blue_1", "place": [0.2639, 0.2512]}, {"box": "blue_2", "place": [0.2526, 0.1653]}]', cost: 7.514723,
  lower_bound: 5.951168, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0224}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.558, 0.762]
  red_2:
    color: red
    position: [0.878, 0.278]
  red_3:
    color: red
    position: [0.072, 0.722]
  blue_1:
    color: blue
    position: [0.076, 0.465]
  blue_2:
    color: blue
    position: [0.132, 0.192]
  blue_3:
    color: blue
    position: [1.017, 0.521]
bowls:
  bowl_1:
    center: [0.922, 0.51]
    radius: 0.044
shapes:
- type: circle
  color: red
  center: [0.162, 0.635]
  radius: 0.054
- type: circle
  color: blue
  center: [0.283, 0.205]
  radius: 0.05
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
