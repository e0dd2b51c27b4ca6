task: shape_formation
id: t3_02
tier: 3
seed: 7300003
reference: {answer: '[{"box": "red_2", "place": [0.4263, 0.3981]}, {"box": "blue_5", "place": [0.6654,
    0.6597]}, {"box": "red_4", "place": [0.476, 0.5837]}, {"box": "red_1", "place": [0.3574, 0.5775]},
    {"box": "red_5", "place": [0.3267, 0.4628]}, {"box": "blue_2", "place": [0.649, 0.5349]}, {"box":
    "blue_4", "place": [0.7625, 0.4808]}, {"box": "blue_1", "place": [0.8491, 0.572]}, {"box": "red_3",
    "place": [0.5186, 0.4729]}, {"box": "blue_3", "place": [0.7891, 0.6826]}]', cost: 11.850419, lower_bound: 8.852178,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0026}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.208, 0.589]
  red_2:
    color: red
    position: [0.521, 0.048]
  red_3:
    color: red
    position: [1.15, 0.426]
  red_4:
    color: red
    position: [1.037, 0.765]
  red_5:
    color: red
    position: [0.11, 0.366]
  blue_1:
    color: blue
    position: [0.917, 0.229]
  blue_2:
    color: blue
    position: [0.251, 0.265]
  blue_3:
    color: blue
    position: [0.542, 0.515]
  blue_4:
    color: blue
    position: [0.541, 0.099]
  blue_5:
    color: blue
    position: [0.205, 0.239]
bowls:
  bowl_1:
    center: [0.421, 0.178]
    radius: 0.059
  bowl_2:
    center: [0.843, 0.278]
    radius: 0.053
  bowl_3:
    center: [0.937, 0.536]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.421, 0.499]
  radius: 0.101
- type: circle
  color: blue
  center: [0.743, 0.586]
  radius: 0.107
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
