task: shape_formation
id: t3_13
tier: 3
seed: 7300014
reference: {answer: '[{"box": "red_2", "place": [0.3139, 0.2548]}, {"box": "red_3", "place": [0.248, 0.3406]},
    {"box": "blue_3", "place": [0.7629, 0.5222]}, {"box": "red_4", "place": [0.3093, 0.4297]}, {"box":
    "blue_4", "place": [0.8912, 0.6575]}, {"box": "blue_5", "place": [0.7779, 0.6365]}, {"box": "blue_1",
    "place": [0.8669, 0.4726]}, {"box": "blue_2", "place": [0.9462, 0.5562]}, {"box": "red_1", "place":
    [0.413, 0.399]}, {"box": "red_5", "place": [0.4158, 0.2909]}]', cost: 10.381075, lower_bound: 8.232726,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0073}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.071, 0.566]
  red_2:
    color: red
    position: [0.373, 0.124]
  red_3:
    color: red
    position: [0.149, 0.354]
  red_4:
    color: red
    position: [0.715, 0.552]
  red_5:
    color: red
    position: [0.501, 0.337]
  blue_1:
    color: blue
    position: [0.759, 0.32]
  blue_2:
    color: blue
    position: [0.807, 0.33]
  blue_3:
    color: blue
    position: [0.147, 0.032]
  blue_4:
    color: blue
    position: [0.505, 0.686]
  blue_5:
    color: blue
    position: [0.61, 0.667]
bowls:
  bowl_1:
    center: [0.921, 0.259]
    radius: 0.062
  bowl_2:
    center: [0.416, 0.661]
    radius: 0.058
  bowl_3:
    center: [0.514, 0.08]
    radius: 0.06
shapes:
- type: circle
  color: red
  center: [0.34, 0.343]
  radius: 0.092
- type: circle
  color: blue
  center: [0.849, 0.569]
  radius: 0.098
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
