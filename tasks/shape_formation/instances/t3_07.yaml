task: shape_formation
id: t3_07
tier: 3
seed: 7300008
reference: {answer: '[{"box": "blue_3", "place": [0.5476, 0.2602]}, {"box": "red_4", "place": [0.2895,
    0.4765]}, {"box": "red_3", "place": [0.2179, 0.397]}, {"box": "red_2", "place": [0.1202, 0.4405]},
    {"box": "red_5", "place": [0.1314, 0.5469]}, {"box": "blue_2", "place": [0.5448, 0.366]}, {"box":
    "red_1", "place": [0.236, 0.5691]}, {"box": "blue_5", "place": [0.6446, 0.4013]}, {"box": "blue_1",
    "place": [0.709, 0.3174]}, {"box": "blue_4", "place": [0.649, 0.2302]}]', cost: 10.86816, lower_bound: 8.692198,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0021}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.51, 0.549]
  red_2:
    color: red
    position: [0.172, 0.024]
  red_3:
    color: red
    position: [0.232, 0.284]
  red_4:
    color: red
    position: [0.689, 0.094]
  red_5:
    color: red
    position: [0.144, 0.327]
  blue_1:
    color: blue
    position: [0.876, 0.623]
  blue_2:
    color: blue
    position: [0.116, 0.683]
  blue_3:
    color: blue
    position: [0.296, 0.021]
  blue_4:
    color: blue
    position: [0.998, 0.379]
  blue_5:
    color: blue
    position: [0.479, 0.621]
bowls:
  bowl_1:
    center: [0.742, 0.227]
    radius: 0.067
  bowl_2:
    center: [0.737, 0.68]
    radius: 0.045
  bowl_3:
    center: [0.37, 0.618]
    radius: 0.059
shapes:
- type: circle
  color: red
  center: [0.199, 0.486]
  radius: 0.091
- type: circle
  color: blue
  center: [0.619, 0.315]
  radius: 0.09
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
