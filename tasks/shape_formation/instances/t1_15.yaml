task: shape_formation
id: t1_15
tier: 1
seed: 7100016
reference: {answer: '[{"box": "red_3", "place": [0.1477, 0.5836]}, {"box": "blue_1", "place": [0.1735,
    0.4615]}, {"box": "blue_2", "place": [0.2349, 0.3651]}, {"box": "red_1", "place": [0.0598, 0.6156]},
    {"box": "blue_3", "place": [0.2877, 0.4665]}, {"box": "red_2", "place": [0.1315, 0.6757]}]', cost: 7.256093,
  lower_bound: 5.702608, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0286}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.386, 0.388]
  red_2:
    color: red
    position: [0.971, 0.647]
  red_3:
    color: red
    position: [1.018, 0.328]
  blue_1:
    color: blue
    position: [0.18, 0.51]
  blue_2:
    color: blue
    position: [0.233, 0.295]
  blue_3:
    color: blue
    position: [0.091, 0.669]
bowls:
  bowl_1:
    center: [0.751, 0.513]
    radius: 0.059
shapes:
- type: circle
  color: red
  center: [0.113, 0.625]
  radius: 0.054
- type: circle
  color: blue
  center: [0.232, 0.431]
  radius: 0.066
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
