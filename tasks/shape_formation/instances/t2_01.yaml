task: shape_formation
id: t2_01
tier: 2
seed: 7200002
reference: {answer: '[{"box": "red_2", "place": [0.8207, 0.4433]}, {"box": "red_3", "place": [0.7033,
    0.4433]}, {"box": "red_4", "place": [0.7033, 0.5607]}, {"box": "blue_4", "place": [0.962, 0.6268]},
    {"box": "blue_3", "place": [1.0048, 0.73]}, {"box": "red_1", "place": [0.8207, 0.5607]}, {"box": "blue_1",
    "place": [1.0652, 0.584]}, {"box": "blue_2", "place": [1.108, 0.6872]}]', cost: 10.825624, lower_bound: 7.933364,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0228}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.887, 0.712]
  red_2:
    color: red
    position: [0.735, 0.131]
  red_3:
    color: red
    position: [0.429, 0.375]
  red_4:
    color: red
    position: [0.509, 0.427]
  blue_1:
    color: blue
    position: [0.334, 0.564]
  blue_2:
    color: blue
    position: [0.511, 0.704]
  blue_3:
    color: blue
    position: [0.453, 0.756]
  blue_4:
    color: blue
    position: [0.105, 0.619]
bowls:
  bowl_1:
    center: [0.848, 0.223]
    radius: 0.048
  bowl_2:
    center: [0.654, 0.192]
    radius: 0.044
shapes:
- type: circle
  color: red
  center: [0.762, 0.502]
  radius: 0.083
- type: circle
  color: blue
  center: [1.035, 0.657]
  radius: 0.079
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
