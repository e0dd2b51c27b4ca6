task: shape_formation
id: t1_04
tier: 1
seed: 7100005
reference: {answer: '[{"box": "red_1", "place": [0.9687, 0.1473]}, {"box": "blue_2", "place": [1.1284,
    0.5103]}, {"box": "red_3", "place": [0.9871, 0.2301]}, {"box": "red_2", "place": [0.9062, 0.2046]},
    {"box": "blue_1", "place": [1.0363, 0.5265]}, {"box": "blue_3", "place": [1.0964, 0.5982]}]', cost: 9.610304,
  lower_bound: 7.309132, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0186}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.208, 0.114]
  red_2:
    color: red
    position: [0.652, 0.265]
  red_3:
    color: red
    position: [0.565, 0.531]
  blue_1:
    color: blue
    position: [0.307, 0.286]
  blue_2:
    color: blue
    position: [0.877, 0.036]
  blue_3:
    color: blue
    position: [0.239, 0.767]
bowls:
  bowl_1:
    center: [0.553, 0.683]
    radius: 0.049
shapes:
- type: circle
  color: red
  center: [0.954, 0.194]
  radius: 0.049
- type: circle
  color: blue
  center: [1.087, 0.545]
  radius: 0.054
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
