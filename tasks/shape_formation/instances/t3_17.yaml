task: shape_formation
id: t3_17
tier: 3
seed: 7300018
reference: {answer: '[{"box": "red_2", "place": [0.3427, 0.1876]}, {"box": "blue_2", "place": [0.6336,
    0.5406]}, {"box": "blue_4", "place": [0.7444, 0.5799]}, {"box": "red_4", "place": [0.405, 0.2687]},
    {"box": "blue_5", "place": [0.816, 0.4866]}, {"box": "blue_3", "place": [0.7494, 0.3897]}, {"box":
    "blue_1", "place": [0.6367, 0.4231]}, {"box": "red_3", "place": [0.347, 0.353]}, {"box": "red_1",
    "place": [0.249, 0.324]}, {"box": "red_5", "place": [0.2463, 0.2217]}]', cost: 11.193821, lower_bound: 7.963423,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.002}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.316, 0.471]
  red_2:
    color: red
    position: [0.697, 0.2]
  red_3:
    color: red
    position: [0.622, 0.487]
  red_4:
    color: red
    position: [0.962, 0.72]
  red_5:
    color: red
    position: [0.034, 0.318]
  blue_1:
    color: blue
    position: [0.807, 0.258]
  blue_2:
    color: blue
    position: [0.513, 0.768]
  blue_3:
    color: blue
    position: [0.956, 0.313]
  blue_4:
    color: blue
    position: [1.032, 0.746]
  blue_5:
    color: blue
    position: [1.114, 0.281]
bowls:
  bowl_1:
    center: [0.418, 0.38]
    radius: 0.047
  bowl_2:
    center: [0.602, 0.184]
    radius: 0.056
  bowl_3:
    center: [0.208, 0.754]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.318, 0.271]
  radius: 0.087
- type: circle
  color: blue
  center: [0.716, 0.484]
  radius: 0.1
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
