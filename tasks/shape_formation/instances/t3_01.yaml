task: shape_formation
id: t3_01
tier: 3
seed: 7300002
reference: {answer: '[{"box": "blue_4", "place": [0.1947, 0.3363]}, {"box": "red_2", "place": [0.8938,
    0.2765]}, {"box": "red_5", "place": [1.0956, 0.2499]}, {"box": "red_3", "place": [0.985, 0.1899]},
    {"box": "red_1", "place": [1.0727, 0.3736]}, {"box": "red_4", "place": [0.9479, 0.39]}, {"box": "blue_5",
    "place": [0.244, 0.5416]}, {"box": "blue_2", "place": [0.1139, 0.5314]}, {"box": "blue_1", "place":
    [0.2939, 0.4211]}, {"box": "blue_3", "place": [0.0834, 0.4045]}]', cost: 10.871313, lower_bound: 7.626668,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0023}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.086, 0.497]
  red_2:
    color: red
    position: [0.65, 0.296]
  red_3:
    color: red
    position: [1.026, 0.222]
  red_4:
    color: red
    position: [1.032, 0.413]
  red_5:
    color: red
    position: [1.007, 0.335]
  blue_1:
    color: blue
    position: [0.609, 0.452]
  blue_2:
    color: blue
    position: [0.564, 0.729]
  blue_3:
    color: blue
    position: [0.711, 0.516]
  blue_4:
    color: blue
    position: [0.443, 0.131]
  blue_5:
    color: blue
    position: [0.898, 0.651]
bowls:
  bowl_1:
    center: [0.442, 0.591]
    radius: 0.065
  bowl_2:
    center: [0.814, 0.273]
    radius: 0.047
  bowl_3:
    center: [0.17, 0.606]
    radius: 0.059
shapes:
- type: circle
  color: red
  center: [0.999, 0.296]
  radius: 0.107
- type: circle
  color: blue
  center: [0.186, 0.447]
  radius: 0.111
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
