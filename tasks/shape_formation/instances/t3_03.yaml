task: shape_formation
id: t3_03
tier: 3
seed: 7300004
reference: {answer: '[{"box": "red_1", "place": [0.483, 0.0763]}, {"box": "red_5", "place": [0.4425, 0.174]},
    {"box": "red_3", "place": [0.5229, 0.2427]}, {"box": "blue_4", "place": [0.8895, 0.577]}, {"box":
    "blue_3", "place": [0.9645, 0.6482]}, {"box": "blue_1", "place": [1.0554, 0.5989]}, {"box": "red_2",
    "place": [0.6131, 0.1874]}, {"box": "red_4", "place": [0.5885, 0.0846]}, {"box": "blue_2", "place":
    [1.0366, 0.4972]}, {"box": "blue_5", "place": [0.934, 0.4837]}]', cost: 10.170213, lower_bound: 7.799344,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0166}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.341, 0.153]
  red_2:
    color: red
    position: [1.096, 0.561]
  red_3:
    color: red
    position: [0.349, 0.443]
  red_4:
    color: red
    position: [0.533, 0.156]
  red_5:
    color: red
    position: [0.17, 0.203]
  blue_1:
    color: blue
    position: [1.154, 0.43]
  blue_2:
    color: blue
    position: [0.98, 0.136]
  blue_3:
    color: blue
    position: [0.855, 0.705]
  blue_4:
    color: blue
    position: [0.45, 0.536]
  blue_5:
    color: blue
    position: [0.951, 0.269]
bowls:
  bowl_1:
    center: [0.124, 0.679]
    radius: 0.064
  bowl_2:
    center: [0.225, 0.273]
    radius: 0.049
  bowl_3:
    center: [0.681, 0.717]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.53, 0.153]
  radius: 0.09
- type: circle
  color: blue
  center: [0.976, 0.561]
  radius: 0.088
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
