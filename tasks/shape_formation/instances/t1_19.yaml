task: shape_formation
id: t1_19
tier: 1
seed: 7100020
reference: {answer: '[{"box": "red_3", "place": [0.7548, 0.0666]}, {"box": "red_2", "place": [0.7758,
    0.1613]}, {"box": "red_1", "place": [0.6833, 0.1321]}, {"box": "blue_1", "place": [0.2658, 0.2862]},
    {"box": "blue_3", "place": [0.3135, 0.3543]}, {"box": "blue_2", "place": [0.2307, 0.3615]}]', cost: 7.630527,
  lower_bound: 5.59738, bound_method: 'each box off its outline moved once (2 handling + distance to its
    outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later empty
    leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0269}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.9, 0.283]
  red_2:
    color: red
    position: [1.01, 0.337]
  red_3:
    color: red
    position: [1.064, 0.039]
  blue_1:
    color: blue
    position: [0.716, 0.228]
  blue_2:
    color: blue
    position: [0.737, 0.399]
  blue_3:
    color: blue
    position: [0.916, 0.395]
bowls:
  bowl_1:
    center: [0.384, 0.688]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.738, 0.12]
  radius: 0.056
- type: circle
  color: blue
  center: [0.27, 0.334]
  radius: 0.048
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
