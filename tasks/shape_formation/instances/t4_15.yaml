task: shape_formation
id: t4_15
tier: 4
seed: 7400016
reference: {answer: '[{"box": "blue_6", "place": [0.604, 0.239]}, {"box": "red_3", "place": [0.3591, 0.3472]},
    {"box": "blue_1", "place": [0.5605, 0.3635]}, {"box": "red_4", "place": [0.2627, 0.4955]}, {"box":
    "red_2", "place": [0.257, 0.3863]}, {"box": "blue_2", "place": [0.517, 0.488]}, {"box": "blue_3",
    "place": [0.7759, 0.4389]}, {"box": "red_5", "place": [0.3683, 0.5238]}, {"box": "blue_5", "place":
    [0.6466, 0.4635]}, {"box": "blue_4", "place": [0.6899, 0.3389]}, {"box": "red_1", "place": [0.4279,
    0.4321]}]', cost: 12.114869, lower_bound: 8.940513, bound_method: 'each box off its outline moved
    once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the least
    start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0108}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.844, 0.425]
  red_2:
    color: red
    position: [0.332, 0.389]
  red_3:
    color: red
    position: [0.885, 0.098]
  red_4:
    color: red
    position: [0.544, 0.489]
  red_5:
    color: red
    position: [1.052, 0.584]
  blue_1:
    color: blue
    position: [0.396, 0.225]
  blue_2:
    color: blue
    position: [0.158, 0.093]
  blue_3:
    color: blue
    position: [0.969, 0.667]
  blue_4:
    color: blue
    position: [0.806, 0.327]
  blue_5:
    color: blue
    position: [0.819, 0.684]
  blue_6:
    color: blue
    position: [0.405, 0.135]
bowls:
  bowl_1:
    center: [0.492, 0.393]
    radius: 0.044
  bowl_2:
    center: [0.979, 0.184]
    radius: 0.051
  bowl_3:
    center: [0.284, 0.191]
    radius: 0.042
shapes:
- type: circle
  color: red
  center: [0.335, 0.437]
  radius: 0.093
- type: polygon
  color: blue
  vertices:
  - [0.517, 0.488]
  - [0.604, 0.239]
  - [0.776, 0.439]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
