task: shape_formation
id: t4_08
tier: 4
seed: 7400009
reference: {answer: '[{"box": "red_5", "place": [0.905, 0.3182]}, {"box": "red_2", "place": [0.807, 0.247]},
    {"box": "red_3", "place": [0.8675, 0.4333]}, {"box": "blue_5", "place": [0.2545, 0.5583]}, {"box":
    "blue_6", "place": [0.1349, 0.5773]}, {"box": "blue_3", "place": [0.0693, 0.5525]}, {"box": "red_1",
    "place": [0.7465, 0.4333]}, {"box": "blue_4", "place": [0.1123, 0.4394]}, {"box": "blue_1", "place":
    [0.2429, 0.4892]}, {"box": "red_4", "place": [0.709, 0.3182]}, {"box": "blue_2", "place": [0.1665,
    0.3953]}]', cost: 14.065035, lower_bound: 9.356903, bound_method: 'each box off its outline moved
    once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the least
    start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0238}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.003, 0.767]
  red_2:
    color: red
    position: [1.09, 0.388]
  red_3:
    color: red
    position: [1.033, 0.699]
  red_4:
    color: red
    position: [0.295, 0.545]
  red_5:
    color: red
    position: [1.13, 0.448]
  blue_1:
    color: blue
    position: [0.341, 0.49]
  blue_2:
    color: blue
    position: [0.651, 0.054]
  blue_3:
    color: blue
    position: [0.243, 0.701]
  blue_4:
    color: blue
    position: [0.774, 0.501]
  blue_5:
    color: blue
    position: [0.853, 0.67]
  blue_6:
    color: blue
    position: [0.761, 0.731]
bowls:
  bowl_1:
    center: [0.151, 0.676]
    radius: 0.062
  bowl_2:
    center: [0.595, 0.558]
    radius: 0.043
  bowl_3:
    center: [0.832, 0.145]
    radius: 0.062
shapes:
- type: circle
  color: red
  center: [0.807, 0.35]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.141, 0.364]
  - [0.294, 0.552]
  - [0.055, 0.59]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
