task: shape_formation
id: t2_07
tier: 2
seed: 7200008
reference: {answer: '[{"box": "red_1", "place": [1.071, 0.3256]}, {"box": "blue_3", "place": [0.2549,
    0.3497]}, {"box": "red_2", "place": [0.9746, 0.39]}, {"box": "blue_4", "place": [0.2853, 0.4499]},
    {"box": "red_4", "place": [1.1354, 0.422]}, {"box": "blue_1", "place": [0.1547, 0.3801]}, {"box":
    "blue_2", "place": [0.1851, 0.4803]}, {"box": "red_3", "place": [1.039, 0.4864]}]', cost: 11.063923,
  lower_bound: 9.177007, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0147}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.554, 0.151]
  red_2:
    color: red
    position: [0.197, 0.418]
  red_3:
    color: red
    position: [0.333, 0.679]
  red_4:
    color: red
    position: [0.288, 0.547]
  blue_1:
    color: blue
    position: [0.897, 0.038]
  blue_2:
    color: blue
    position: [0.279, 0.664]
  blue_3:
    color: blue
    position: [0.974, 0.053]
  blue_4:
    color: blue
    position: [0.814, 0.343]
bowls:
  bowl_1:
    center: [0.839, 0.218]
    radius: 0.053
  bowl_2:
    center: [0.071, 0.399]
    radius: 0.05
shapes:
- type: circle
  color: red
  center: [1.055, 0.406]
  radius: 0.082
- type: circle
  color: blue
  center: [0.22, 0.415]
  radius: 0.074
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
