task: shape_formation
id: t1_00
tier: 1
seed: 7100001
reference: {answer: '[{"box": "red_2", "place": [0.8937, 0.7324]}, {"box": "blue_3", "place": [0.9701,
    0.3037]}, {"box": "red_3", "place": [0.9112, 0.6335]}, {"box": "blue_1", "place": [0.9476, 0.3874]},
    {"box": "blue_2", "place": [1.0313, 0.3649]}, {"box": "red_1", "place": [0.9881, 0.6981]}]', cost: 6.730744,
  lower_bound: 5.383836, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0265}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.115, 0.446]
  red_2:
    color: red
    position: [0.608, 0.178]
  red_3:
    color: red
    position: [0.757, 0.149]
  blue_1:
    color: blue
    position: [0.884, 0.453]
  blue_2:
    color: blue
    position: [0.991, 0.456]
  blue_3:
    color: blue
    position: [0.335, 0.372]
bowls:
  bowl_1:
    center: [0.304, 0.155]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.931, 0.688]
  radius: 0.058
- type: circle
  color: blue
  center: [0.983, 0.352]
  radius: 0.05
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
