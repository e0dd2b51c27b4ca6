task: shape_formation
id: t3_11
tier: 3
seed: 7300012
reference: {answer: '[{"box": "red_4", "place": [0.8473, 0.4158]}, {"box": "blue_3", "place": [0.2587,
    0.2556]}, {"box": "red_2", "place": [0.8272, 0.5245]}, {"box": "blue_2", "place": [0.2445, 0.364]},
    {"box": "blue_4", "place": [0.137, 0.3839]}, {"box": "blue_1", "place": [0.0848, 0.2879]}, {"box":
    "red_3", "place": [0.9243, 0.5772]}, {"box": "red_1", "place": [0.9569, 0.4014]}, {"box": "blue_5",
    "place": [0.1601, 0.2086]}, {"box": "red_5", "place": [1.0044, 0.5011]}]', cost: 13.133144, lower_bound: 10.27989,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0226}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.767, 0.096]
  red_2:
    color: red
    position: [0.178, 0.53]
  red_3:
    color: red
    position: [0.084, 0.678]
  red_4:
    color: red
    position: [0.533, 0.043]
  red_5:
    color: red
    position: [0.627, 0.079]
  blue_1:
    color: blue
    position: [0.115, 0.54]
  blue_2:
    color: blue
    position: [0.623, 0.586]
  blue_3:
    color: blue
    position: [0.84, 0.348]
  blue_4:
    color: blue
    position: [0.137, 0.63]
  blue_5:
    color: blue
    position: [1.101, 0.159]
bowls:
  bowl_1:
    center: [0.288, 0.162]
    radius: 0.062
  bowl_2:
    center: [1.054, 0.69]
    radius: 0.069
  bowl_3:
    center: [0.533, 0.299]
    radius: 0.047
shapes:
- type: circle
  color: red
  center: [0.912, 0.484]
  radius: 0.094
- type: circle
  color: blue
  center: [0.177, 0.3]
  radius: 0.093
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
