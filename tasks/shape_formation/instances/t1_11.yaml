task: shape_formation
id: t1_11
tier: 1
seed: 7100012
reference: {answer: '[{"box": "blue_3", "place": [0.1918, 0.3929]}, {"box": "red_3", "place": [0.9529,
    0.5459]}, {"box": "blue_2", "place": [0.2809, 0.4497]}, {"box": "red_2", "place": [1.0241, 0.461]},
    {"box": "blue_1", "place": [0.1872, 0.4984]}, {"box": "red_1", "place": [1.062, 0.5651]}]', cost: 8.265649,
  lower_bound: 7.212039, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0185}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.177, 0.736]
  red_2:
    color: red
    position: [0.552, 0.548]
  red_3:
    color: red
    position: [0.363, 0.658]
  blue_1:
    color: blue
    position: [0.533, 0.662]
  blue_2:
    color: blue
    position: [0.729, 0.706]
  blue_3:
    color: blue
    position: [0.238, 0.021]
bowls:
  bowl_1:
    center: [0.384, 0.325]
    radius: 0.048
shapes:
- type: circle
  color: red
  center: [1.013, 0.524]
  radius: 0.064
- type: circle
  color: blue
  center: [0.22, 0.447]
  radius: 0.061
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
