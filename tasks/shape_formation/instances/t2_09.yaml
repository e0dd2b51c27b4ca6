task: shape_formation
id: t2_09
tier: 2
seed: 7200010
reference: {answer: '[{"box": "red_4", "place": [0.9058, 0.1944]}, {"box": "blue_2", "place": [0.341,
    0.4634]}, {"box": "red_1", "place": [0.9856, 0.2598]}, {"box": "blue_4", "place": [0.3306, 0.569]},
    {"box": "red_2", "place": [0.8404, 0.2742]}, {"box": "blue_3", "place": [0.2354, 0.453]}, {"box":
    "blue_1", "place": [0.225, 0.5586]}, {"box": "red_3", "place": [0.9202, 0.3396]}]', cost: 11.397542,
  lower_bound: 9.512823, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0022}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.467, 0.438]
  red_2:
    color: red
    position: [0.057, 0.519]
  red_3:
    color: red
    position: [0.064, 0.728]
  red_4:
    color: red
    position: [0.087, 0.115]
  blue_1:
    color: blue
    position: [0.139, 0.6]
  blue_2:
    color: blue
    position: [0.802, 0.028]
  blue_3:
    color: blue
    position: [0.347, 0.101]
  blue_4:
    color: blue
    position: [1.111, 0.106]
bowls:
  bowl_1:
    center: [0.167, 0.359]
    radius: 0.042
  bowl_2:
    center: [0.211, 0.109]
    radius: 0.049
shapes:
- type: circle
  color: red
  center: [0.913, 0.267]
  radius: 0.073
- type: circle
  color: blue
  center: [0.283, 0.511]
  radius: 0.075
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
