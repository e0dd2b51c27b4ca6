task: shape_formation
id: t1_16
tier: 1
seed: 7100017
reference: {answer: '[{"box": "red_3", "place": [0.611, 0.352]}, {"box": "blue_1", "place": [0.4299, 0.7335]},
    {"box": "red_1", "place": [0.6647, 0.445]}, {"box": "blue_2", "place": [0.4632, 0.6278]}, {"box":
    "blue_3", "place": [0.355, 0.6518]}, {"box": "red_2", "place": [0.5573, 0.445]}]', cost: 8.191679,
  lower_bound: 6.517517, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.003}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.74, 0.708]
  red_2:
    color: red
    position: [0.166, 0.607]
  red_3:
    color: red
    position: [0.155, 0.036]
  blue_1:
    color: blue
    position: [1.117, 0.074]
  blue_2:
    color: blue
    position: [0.945, 0.066]
  blue_3:
    color: blue
    position: [0.432, 0.53]
bowls:
  bowl_1:
    center: [1.128, 0.571]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.611, 0.414]
  radius: 0.062
- type: circle
  color: blue
  center: [0.416, 0.671]
  radius: 0.064
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
