task: shape_formation
id: t6_07
tier: 6
seed: 7600008
reference: {answer: '[{"box": "blue_6", "place": [0.4421, 0.2951]}, {"box": "blue_2", "place": [0.4155,
    0.3959]}, {"box": "red_1", "place": [0.6635, 0.3354]}, {"box": "green_4", "place": [0.9105, 0.55]},
    {"box": "red_3", "place": [0.7889, 0.3452]}, {"box": "blue_1", "place": [0.5904, 0.4412]}, {"box":
    "red_5", "place": [0.6341, 0.2131]}, {"box": "red_4", "place": [0.7414, 0.1473]}, {"box": "green_5",
    "place": [0.9985, 0.614]}, {"box": "red_2", "place": [0.837, 0.229]}, {"box": "blue_4", "place": [0.5168,
    0.3683]}, {"box": "green_1", "place": [0.839, 0.5905]}, {"box": "green_2", "place": [0.963, 0.6975]},
    {"box": "blue_5", "place": [0.4897, 0.4691]}, {"box": "blue_3", "place": [0.389, 0.497]}, {"box":
    "green_3", "place": [0.8035, 0.674]}, {"box": "green_6", "place": [0.8915, 0.738]}]', cost: 18.826281,
  lower_bound: 14.501726, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.1334}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.501, 0.465]
  red_2:
    color: red
    position: [1.007, 0.453]
  red_3:
    color: red
    position: [1.022, 0.755]
  red_4:
    color: red
    position: [0.187, 0.152]
  red_5:
    color: red
    position: [0.147, 0.35]
  blue_1:
    color: blue
    position: [0.838, 0.317]
  blue_2:
    color: blue
    position: [0.338, 0.383]
  blue_3:
    color: blue
    position: [0.394, 0.65]
  blue_4:
    color: blue
    position: [1.001, 0.045]
  blue_5:
    color: blue
    position: [1.096, 0.638]
  blue_6:
    color: blue
    position: [0.539, 0.099]
  green_1:
    color: green
    position: [0.05, 0.524]
  green_2:
    color: green
    position: [0.823, 0.632]
  green_3:
    color: green
    position: [0.088, 0.636]
  green_4:
    color: green
    position: [0.606, 0.387]
  green_5:
    color: green
    position: [0.63, 0.149]
  green_6:
    color: green
    position: [0.655, 0.724]
bowls:
  bowl_1:
    center: [0.559, 0.739]
    radius: 0.046
  bowl_2:
    center: [0.386, 0.145]
    radius: 0.048
  bowl_3:
    center: [0.685, 0.475]
    radius: 0.06
  bowl_4:
    center: [0.562, 0.279]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [0.733, 0.254]
  radius: 0.107
- type: polygon
  color: blue
  vertices:
  - [0.389, 0.497]
  - [0.442, 0.295]
  - [0.591, 0.441]
- type: polygon
  color: green
  vertices:
  - [0.919, 0.758]
  - [0.787, 0.662]
  - [0.883, 0.53]
  - [1.015, 0.626]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
