task: shape_formation
id: t4_09
tier: 4
seed: 7400010
reference: {answer: '[{"box": "blue_1", "place": [0.9446, 0.2427]}, {"box": "red_5", "place": [0.856,
    0.5]}, {"box": "red_1", "place": [0.7876, 0.5942]}, {"box": "blue_3", "place": [0.9645, 0.4192]},
    {"box": "red_4", "place": [0.7876, 0.4058]}, {"box": "blue_6", "place": [0.8538, 0.2536]}, {"box":
    "red_3", "place": [0.6769, 0.4418]}, {"box": "blue_4", "place": [0.9093, 0.3461]}, {"box": "red_2",
    "place": [0.6769, 0.5582]}, {"box": "blue_5", "place": [1.017, 0.3251]}, {"box": "blue_2", "place":
    [1.0524, 0.2412]}]', cost: 11.708923, lower_bound: 8.736366, bound_method: 'each box off its outline
    moved once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the
    least start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt,
  seconds: 0.0208}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.928, 0.603]
  red_2:
    color: red
    position: [0.827, 0.46]
  red_3:
    color: red
    position: [0.607, 0.281]
  red_4:
    color: red
    position: [0.789, 0.376]
  red_5:
    color: red
    position: [0.928, 0.305]
  blue_1:
    color: blue
    position: [0.093, 0.308]
  blue_2:
    color: blue
    position: [1.164, 0.26]
  blue_3:
    color: blue
    position: [0.854, 0.559]
  blue_4:
    color: blue
    position: [0.64, 0.341]
  blue_5:
    color: blue
    position: [0.166, 0.674]
  blue_6:
    color: blue
    position: [0.368, 0.297]
bowls:
  bowl_1:
    center: [0.953, 0.535]
    radius: 0.041
  bowl_2:
    center: [0.099, 0.603]
    radius: 0.049
  bowl_3:
    center: [1.137, 0.459]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.757, 0.5]
  radius: 0.099
- type: polygon
  color: blue
  vertices:
  - [0.848, 0.244]
  - [1.064, 0.241]
  - [0.959, 0.429]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
