task: shape_formation
id: t2_08
tier: 2
seed: 7200009
reference: {answer: '[{"box": "blue_4", "place": [0.9661, 0.4584]}, {"box": "blue_3", "place": [0.9134,
    0.5569]}, {"box": "blue_2", "place": [1.0119, 0.6096]}, {"box": "red_3", "place": [0.815, 0.2781]},
    {"box": "red_4", "place": [0.9141, 0.255]}, {"box": "red_2", "place": [0.891, 0.1559]}, {"box": "red_1",
    "place": [0.7919, 0.179]}, {"box": "blue_1", "place": [1.0646, 0.5111]}]', cost: 10.92599, lower_bound: 6.969687,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0021}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.388, 0.135]
  red_2:
    color: red
    position: [0.917, 0.139]
  red_3:
    color: red
    position: [0.122, 0.513]
  red_4:
    color: red
    position: [0.902, 0.213]
  blue_1:
    color: blue
    position: [0.609, 0.17]
  blue_2:
    color: blue
    position: [0.939, 0.599]
  blue_3:
    color: blue
    position: [0.034, 0.713]
  blue_4:
    color: blue
    position: [0.147, 0.116]
bowls:
  bowl_1:
    center: [1.105, 0.725]
    radius: 0.05
  bowl_2:
    center: [0.998, 0.124]
    radius: 0.047
shapes:
- type: circle
  color: red
  center: [0.853, 0.217]
  radius: 0.072
- type: circle
  color: blue
  center: [0.989, 0.534]
  radius: 0.079
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
