task: shape_formation
id: t2_11
tier: 2
seed: 7200012
reference: {answer: '[{"box": "red_2", "place": [0.9644, 0.6502]}, {"box": "blue_1", "place": [1.0672,
    0.3267]}, {"box": "red_4", "place": [1.1316, 0.6338]}, {"box": "blue_4", "place": [0.9743, 0.3082]},
    {"box": "blue_2", "place": [1.0857, 0.2338]}, {"box": "blue_3", "place": [0.9928, 0.2153]}, {"box":
    "red_1", "place": [1.0398, 0.5584]}, {"box": "red_3", "place": [1.0562, 0.7256]}]', cost: 12.043806,
  lower_bound: 8.193078, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0107}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.717, 0.038]
  red_2:
    color: red
    position: [0.031, 0.034]
  red_3:
    color: red
    position: [0.18, 0.166]
  red_4:
    color: red
    position: [1.026, 0.366]
  blue_1:
    color: blue
    position: [0.383, 0.439]
  blue_2:
    color: blue
    position: [0.957, 0.064]
  blue_3:
    color: blue
    position: [0.899, 0.028]
  blue_4:
    color: blue
    position: [0.707, 0.271]
bowls:
  bowl_1:
    center: [0.279, 0.725]
    radius: 0.041
  bowl_2:
    center: [0.858, 0.486]
    radius: 0.043
shapes:
- type: circle
  color: red
  center: [1.048, 0.642]
  radius: 0.084
- type: circle
  color: blue
  center: [1.03, 0.271]
  radius: 0.067
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
