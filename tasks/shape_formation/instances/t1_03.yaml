task: shape_formation
id: t1_03
tier: 1
seed: 7100004
reference: {answer: '[{"box": "red_3", "place": [0.794, 0.5825]}, {"box": "blue_3", "place": [0.6568,
    0.5134]}, {"box": "blue_2", "place": [0.5943, 0.5707]}, {"box": "blue_1", "place": [0.5759, 0.4879]},
    {"box": "red_2", "place": [0.7296, 0.6663]}, {"box": "red_1", "place": [0.8344, 0.6801]}]', cost: 7.559161,
  lower_bound: 6.396387, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0185}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.029, 0.765]
  red_2:
    color: red
    position: [0.068, 0.05]
  red_3:
    color: red
    position: [0.569, 0.217]
  blue_1:
    color: blue
    position: [0.317, 0.451]
  blue_2:
    color: blue
    position: [0.38, 0.589]
  blue_3:
    color: blue
    position: [1.015, 0.326]
bowls:
  bowl_1:
    center: [0.102, 0.391]
    radius: 0.055
shapes:
- type: circle
  color: red
  center: [0.786, 0.643]
  radius: 0.061
- type: circle
  color: blue
  center: [0.609, 0.524]
  radius: 0.049
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
