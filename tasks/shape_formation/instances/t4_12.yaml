task: shape_formation
id: t4_12
tier: 4
seed: 7400013
reference: {answer: '[{"box": "blue_6", "place": [0.9036, 0.0874]}, {"box": "red_3", "place": [0.9302,
    0.3835]}, {"box": "blue_5", "place": [0.9557, 0.2601]}, {"box": "red_4", "place": [0.8525, 0.3016]},
    {"box": "red_2", "place": [0.8763, 0.4826]}, {"box": "red_1", "place": [0.7654, 0.4621]}, {"box":
    "red_5", "place": [0.7506, 0.3502]}, {"box": "blue_1", "place": [0.8756, 0.1905]}, {"box": "blue_4",
    "place": [0.8034, 0.1225]}, {"box": "blue_3", "place": [0.9781, 0.1631]}, {"box": "blue_2", "place":
    [0.9981, 0.0589]}]', cost: 12.978187, lower_bound: 9.171716, bound_method: 'each box off its outline
    moved once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the
    least start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt,
  seconds: 0.0038}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.794, 0.646]
  red_2:
    color: red
    position: [0.892, 0.527]
  red_3:
    color: red
    position: [1.094, 0.564]
  red_4:
    color: red
    position: [1.007, 0.549]
  red_5:
    color: red
    position: [0.457, 0.454]
  blue_1:
    color: blue
    position: [0.684, 0.286]
  blue_2:
    color: blue
    position: [1.129, 0.104]
  blue_3:
    color: blue
    position: [0.196, 0.706]
  blue_4:
    color: blue
    position: [0.762, 0.13]
  blue_5:
    color: blue
    position: [1.056, 0.774]
  blue_6:
    color: blue
    position: [0.071, 0.056]
bowls:
  bowl_1:
    center: [0.079, 0.424]
    radius: 0.068
  bowl_2:
    center: [0.536, 0.397]
    radius: 0.041
  bowl_3:
    center: [0.745, 0.224]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.835, 0.396]
  radius: 0.096
- type: polygon
  color: blue
  vertices:
  - [0.959, 0.263]
  - [0.799, 0.124]
  - [0.999, 0.054]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
