task: shape_formation
id: t4_16
tier: 4
seed: 7400017
reference: {answer: '[{"box": "red_5", "place": [0.3745, 0.1477]}, {"box": "red_2", "place": [0.3854,
    0.3567]}, {"box": "red_1", "place": [0.2605, 0.3232]}, {"box": "blue_5", "place": [0.6639, 0.3177]},
    {"box": "blue_2", "place": [0.8267, 0.1555]}, {"box": "red_4", "place": [0.2537, 0.1941]}, {"box":
    "blue_1", "place": [0.5743, 0.2274]}, {"box": "blue_3", "place": [0.7039, 0.1879]}, {"box": "blue_6",
    "place": [0.7629, 0.4101]}, {"box": "blue_4", "place": [0.7962, 0.2875]}, {"box": "red_3", "place":
    [0.4558, 0.2482]}]', cost: 12.658427, lower_bound: 9.1545, bound_method: 'each box off its outline
    moved once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the
    least start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt,
  seconds: 0.0032}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.146, 0.58]
  red_2:
    color: red
    position: [0.51, 0.344]
  red_3:
    color: red
    position: [1.104, 0.272]
  red_4:
    color: red
    position: [1.033, 0.251]
  red_5:
    color: red
    position: [0.742, 0.042]
  blue_1:
    color: blue
    position: [0.18, 0.157]
  blue_2:
    color: blue
    position: [0.939, 0.376]
  blue_3:
    color: blue
    position: [0.744, 0.165]
  blue_4:
    color: blue
    position: [1.062, 0.588]
  blue_5:
    color: blue
    position: [0.348, 0.703]
  blue_6:
    color: blue
    position: [0.982, 0.618]
bowls:
  bowl_1:
    center: [0.392, 0.069]
    radius: 0.047
  bowl_2:
    center: [1.101, 0.731]
    radius: 0.068
  bowl_3:
    center: [1.106, 0.367]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.346, 0.254]
  radius: 0.11
- type: polygon
  color: blue
  vertices:
  - [0.767, 0.414]
  - [0.569, 0.229]
  - [0.828, 0.15]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
