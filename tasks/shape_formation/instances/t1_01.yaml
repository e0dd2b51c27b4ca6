task: shape_formation
id: t1_01
tier: 1
seed: 7100002
reference: {answer: '[{"box": "red_1", "place": [0.6154, 0.3552]}, {"box": "red_2", "place": [0.6727,
    0.4177]}, {"box": "blue_3", "place": [0.1859, 0.1269]}, {"box": "red_3", "place": [0.5899, 0.4361]},
    {"box": "blue_2", "place": [0.2197, 0.2196]}, {"box": "blue_1", "place": [0.1224, 0.2025]}]', cost: 8.886342,
  lower_bound: 7.665702, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0019}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.899, 0.054]
  red_2:
    color: red
    position: [0.915, 0.317]
  red_3:
    color: red
    position: [0.35, 0.769]
  blue_1:
    color: blue
    position: [0.08, 0.775]
  blue_2:
    color: blue
    position: [0.874, 0.738]
  blue_3:
    color: blue
    position: [0.918, 0.561]
bowls:
  bowl_1:
    center: [0.981, 0.733]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [0.626, 0.403]
  radius: 0.049
- type: circle
  color: blue
  center: [0.176, 0.183]
  radius: 0.057
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
