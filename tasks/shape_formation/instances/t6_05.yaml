task: shape_formation
id: t6_05
tier: 6
seed: 7600006
reference: {answer: '[{"box": "red_3", "place": [0.656, 0.5363]}, {"box": "blue_2", "place": [0.5071,
    0.5803]}, {"box": "blue_1", "place": [0.4405, 0.671]}, {"box": "blue_5", "place": [0.3456, 0.5014]},
    {"box": "green_4", "place": [0.3128, 0.1249]}, {"box": "blue_3", "place": [0.4277, 0.4921]}, {"box":
    "blue_4", "place": [0.3911, 0.6044]}, {"box": "green_1", "place": [0.3488, 0.2396]}, {"box": "green_3",
    "place": [0.4117, 0.0807]}, {"box": "red_5", "place": [0.6781, 0.4173]}, {"box": "green_5", "place":
    [0.5312, 0.2191]}, {"box": "blue_6", "place": [0.5396, 0.5046]}, {"box": "green_2", "place": [0.4323,
    0.2632]}, {"box": "red_2", "place": [0.7981, 0.4015]}, {"box": "red_1", "place": [0.8503, 0.5108]},
    {"box": "red_4", "place": [0.7624, 0.5941]}, {"box": "green_6", "place": [0.4952, 0.1044]}]', cost: 19.294684,
  lower_bound: 13.948092, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.1326}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.117, 0.511]
  red_2:
    color: red
    position: [0.971, 0.045]
  red_3:
    color: red
    position: [0.445, 0.254]
  red_4:
    color: red
    position: [1.028, 0.63]
  red_5:
    color: red
    position: [0.454, 0.069]
  blue_1:
    color: blue
    position: [0.383, 0.659]
  blue_2:
    color: blue
    position: [0.681, 0.422]
  blue_3:
    color: blue
    position: [0.296, 0.305]
  blue_4:
    color: blue
    position: [0.36, 0.591]
  blue_5:
    color: blue
    position: [0.138, 0.657]
  blue_6:
    color: blue
    position: [1.046, 0.129]
  green_1:
    color: green
    position: [0.076, 0.662]
  green_2:
    color: green
    position: [0.837, 0.76]
  green_3:
    color: green
    position: [0.378, 0.306]
  green_4:
    color: green
    position: [0.073, 0.306]
  green_5:
    color: green
    position: [0.968, 0.778]
  green_6:
    color: green
    position: [0.894, 0.653]
bowls:
  bowl_1:
    center: [0.093, 0.477]
    radius: 0.06
  bowl_2:
    center: [0.867, 0.139]
    radius: 0.054
  bowl_3:
    center: [0.671, 0.693]
    radius: 0.064
  bowl_4:
    center: [0.3, 0.673]
    radius: 0.058
shapes:
- type: circle
  color: red
  center: [0.749, 0.492]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.428, 0.688]
  - [0.337, 0.482]
  - [0.561, 0.507]
- type: polygon
  color: green
  vertices:
  - [0.481, 0.059]
  - [0.535, 0.231]
  - [0.363, 0.285]
  - [0.309, 0.113]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
