task: shape_formation
id: t2_12
tier: 2
seed: 7200013
reference: {answer: '[{"box": "red_4", "place": [0.4088, 0.4954]}, {"box": "red_1", "place": [0.3304,
    0.4502]}, {"box": "red_3", "place": [0.2852, 0.5286]}, {"box": "red_2", "place": [0.3636, 0.5738]},
    {"box": "blue_3", "place": [0.8789, 0.7182]}, {"box": "blue_2", "place": [0.7638, 0.6749]}, {"box":
    "blue_1", "place": [0.8071, 0.5598]}, {"box": "blue_4", "place": [0.9222, 0.6031]}]', cost: 9.705795,
  lower_bound: 7.541673, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0026}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.138, 0.276]
  red_2:
    color: red
    position: [0.066, 0.545]
  red_3:
    color: red
    position: [0.181, 0.525]
  red_4:
    color: red
    position: [0.606, 0.132]
  blue_1:
    color: blue
    position: [0.293, 0.091]
  blue_2:
    color: blue
    position: [0.51, 0.649]
  blue_3:
    color: blue
    position: [0.08, 0.643]
  blue_4:
    color: blue
    position: [0.879, 0.292]
bowls:
  bowl_1:
    center: [0.978, 0.064]
    radius: 0.047
  bowl_2:
    center: [0.569, 0.454]
    radius: 0.056
shapes:
- type: circle
  color: red
  center: [0.347, 0.512]
  radius: 0.064
- type: circle
  color: blue
  center: [0.843, 0.639]
  radius: 0.087
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
