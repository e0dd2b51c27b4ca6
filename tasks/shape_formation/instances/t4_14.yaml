task: shape_formation
id: t4_14
tier: 4
seed: 7400015
reference: {answer: '[{"box": "red_2", "place": [0.8253, 0.477]}, {"box": "red_1", "place": [0.8391, 0.5819]},
    {"box": "blue_6", "place": [0.2755, 0.4557]}, {"box": "red_3", "place": [0.6708, 0.5507]}, {"box":
    "blue_4", "place": [0.1906, 0.5211]}, {"box": "red_4", "place": [0.7436, 0.6275]}, {"box": "blue_3",
    "place": [0.289, 0.5617]}, {"box": "blue_5", "place": [0.092, 0.48]}, {"box": "blue_1", "place": [0.1769,
    0.4151]}, {"box": "red_5", "place": [0.7213, 0.4578]}, {"box": "blue_2", "place": [0.2618, 0.3502]}]',
  cost: 13.521327, lower_bound: 10.392712, bound_method: 'each box off its outline moved once (2 handling
    + distance to its outline band / v_max), plus home to the nearest box and the least start-to-outline
    gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0075}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.136, 0.608]
  red_2:
    color: red
    position: [0.762, 0.074]
  red_3:
    color: red
    position: [0.119, 0.187]
  red_4:
    color: red
    position: [0.475, 0.663]
  red_5:
    color: red
    position: [0.24, 0.169]
  blue_1:
    color: blue
    position: [0.114, 0.119]
  blue_2:
    color: blue
    position: [1.109, 0.153]
  blue_3:
    color: blue
    position: [0.841, 0.764]
  blue_4:
    color: blue
    position: [0.676, 0.593]
  blue_5:
    color: blue
    position: [0.283, 0.734]
  blue_6:
    color: blue
    position: [0.735, 0.463]
bowls:
  bowl_1:
    center: [1.112, 0.427]
    radius: 0.06
  bowl_2:
    center: [0.132, 0.651]
    radius: 0.046
  bowl_3:
    center: [0.402, 0.127]
    radius: 0.042
shapes:
- type: circle
  color: red
  center: [0.76, 0.539]
  radius: 0.09
- type: polygon
  color: blue
  vertices:
  - [0.092, 0.48]
  - [0.262, 0.35]
  - [0.289, 0.562]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
