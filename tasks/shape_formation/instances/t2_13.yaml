task: shape_formation
id: t2_13
tier: 2
seed: 7200014
reference: {answer: '[{"box": "blue_3", "place": [0.5701, 0.3943]}, {"box": "red_4", "place": [0.346,
    0.6607]}, {"box": "red_1", "place": [0.2727, 0.592]}, {"box": "red_2", "place": [0.204, 0.6653]},
    {"box": "blue_2", "place": [0.5223, 0.4999]}, {"box": "blue_4", "place": [0.6279, 0.5477]}, {"box":
    "blue_1", "place": [0.6757, 0.4421]}, {"box": "red_3", "place": [0.2773, 0.734]}]', cost: 11.435127,
  lower_bound: 8.632725, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0181}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.475, 0.303]
  red_2:
    color: red
    position: [0.035, 0.46]
  red_3:
    color: red
    position: [1.166, 0.32]
  red_4:
    color: red
    position: [0.963, 0.287]
  blue_1:
    color: blue
    position: [1.145, 0.371]
  blue_2:
    color: blue
    position: [0.409, 0.149]
  blue_3:
    color: blue
    position: [0.473, 0.053]
  blue_4:
    color: blue
    position: [1.129, 0.569]
bowls:
  bowl_1:
    center: [0.64, 0.341]
    radius: 0.054
  bowl_2:
    center: [0.323, 0.085]
    radius: 0.062
shapes:
- type: circle
  color: red
  center: [0.275, 0.663]
  radius: 0.071
- type: circle
  color: blue
  center: [0.599, 0.471]
  radius: 0.082
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
