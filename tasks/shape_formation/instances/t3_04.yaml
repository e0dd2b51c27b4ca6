task: shape_formation
id: t3_04
tier: 3
seed: 7300005
reference: {answer: '[{"box": "red_3", "place": [0.1041, 0.3495]}, {"box": "blue_2", "place": [0.9915,
    0.3933]}, {"box": "red_4", "place": [0.2879, 0.3988]}, {"box": "blue_4", "place": [1.1197, 0.4102]},
    {"box": "red_1", "place": [0.2139, 0.3074]}, {"box": "blue_1", "place": [0.9358, 0.51]}, {"box": "blue_3",
    "place": [1.0296, 0.5991]}, {"box": "blue_5", "place": [1.1433, 0.5374]}, {"box": "red_5", "place":
    [0.2238, 0.4974]}, {"box": "red_2", "place": [0.1103, 0.4669]}]', cost: 13.450989, lower_bound: 11.239085,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0113}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.132, 0.216]
  red_2:
    color: red
    position: [0.731, 0.721]
  red_3:
    color: red
    position: [0.134, 0.124]
  red_4:
    color: red
    position: [1.034, 0.249]
  red_5:
    color: red
    position: [1.125, 0.707]
  blue_1:
    color: blue
    position: [0.292, 0.582]
  blue_2:
    color: blue
    position: [0.196, 0.445]
  blue_3:
    color: blue
    position: [0.942, 0.706]
  blue_4:
    color: blue
    position: [0.336, 0.444]
  blue_5:
    color: blue
    position: [1.061, 0.73]
bowls:
  bowl_1:
    center: [0.962, 0.181]
    radius: 0.063
  bowl_2:
    center: [0.797, 0.217]
    radius: 0.05
  bowl_3:
    center: [0.478, 0.519]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.188, 0.404]
  radius: 0.1
- type: circle
  color: blue
  center: [1.044, 0.49]
  radius: 0.11
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
