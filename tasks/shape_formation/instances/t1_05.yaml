task: shape_formation
id: t1_05
tier: 1
seed: 7100006
reference: {answer: '[{"box": "red_2", "place": [0.9086, 0.1634]}, {"box": "red_3", "place": [1.009, 0.1365]},
    {"box": "blue_3", "place": [0.2481, 0.3738]}, {"box": "red_1", "place": [0.9355, 0.063]}, {"box":
    "blue_2", "place": [0.2777, 0.2633]}, {"box": "blue_1", "place": [0.1672, 0.2929]}]', cost: 7.925025,
  lower_bound: 6.085381, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.002}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.304, 0.674]
  red_2:
    color: red
    position: [0.869, 0.359]
  red_3:
    color: red
    position: [1.038, 0.523]
  blue_1:
    color: blue
    position: [0.188, 0.334]
  blue_2:
    color: blue
    position: [1.002, 0.095]
  blue_3:
    color: blue
    position: [0.768, 0.779]
bowls:
  bowl_1:
    center: [0.568, 0.528]
    radius: 0.051
shapes:
- type: circle
  color: red
  center: [0.951, 0.121]
  radius: 0.06
- type: circle
  color: blue
  center: [0.231, 0.31]
  radius: 0.066
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
