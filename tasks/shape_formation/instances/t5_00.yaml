task: shape_formation
id: t5_00
tier: 5
seed: 7500001
reference: {answer: '[{"box": "green_4", "place": [0.6176666666666667, 0.376]}, {"box": "blue_1", "place":
    [0.6516666666666666, 0.5369999999999999]}, {"box": "blue_4", "place": [0.741, 0.5303333333333333]},
    {"box": "red_4", "place": [0.9447381865272053, 0.4896544321777116]}, {"box": "red_3", "place": [1.0679295189236122,
    0.4819038904914579]}, {"box": "green_1", "place": [0.717, 0.396]}, {"box": "green_3", "place": [0.5183333333333333,
    0.35600000000000004]}, {"box": "blue_5", "place": [0.6649999999999999, 0.7156666666666667]}, {"box":
    "red_2", "place": [0.9944069954494219, 0.2962071935150315]}, {"box": "red_1", "place": [1.0986265310182664,
    0.36234692196810886]}, {"box": "blue_6", "place": [0.837, 0.613]}, {"box": "blue_2", "place": [0.7543333333333333,
    0.7090000000000001]}, {"box": "green_2", "place": [0.419, 0.336]}, {"box": "blue_3", "place": [0.569,
    0.633]}, {"box": "red_5", "place": [0.8992987680814937, 0.3748875618476903]}]', cost: 16.915123, lower_bound: 15.836226,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.6444}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.072, 0.238]
  red_2:
    color: red
    position: [0.1, 0.693]
  red_3:
    color: red
    position: [1.004, 0.57]
  red_4:
    color: red
    position: [0.605, 0.7]
  red_5:
    color: red
    position: [0.446, 0.611]
  blue_1:
    color: blue
    position: [0.72, 0.21]
  blue_2:
    color: blue
    position: [0.873, 0.685]
  blue_3:
    color: blue
    position: [0.135, 0.464]
  blue_4:
    color: blue
    position: [0.741, 0.509]
  blue_5:
    color: blue
    position: [0.118, 0.509]
  blue_6:
    color: blue
    position: [0.987, 0.502]
  green_1:
    color: green
    position: [1.176, 0.599]
  green_2:
    color: green
    position: [0.035, 0.706]
  green_3:
    color: green
    position: [0.414, 0.023]
  green_4:
    color: green
    position: [0.504, 0.086]
bowls:
  bowl_1:
    center: [0.959, 0.156]
    radius: 0.057
  bowl_2:
    center: [0.193, 0.141]
    radius: 0.059
  bowl_3:
    center: [1.121, 0.105]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [1.001, 0.401]
  radius: 0.105
- type: polygon
  color: blue
  vertices:
  - [0.713, 0.757]
  - [0.569, 0.633]
  - [0.693, 0.489]
  - [0.837, 0.613]
- type: line
  color: green
  start: [0.419, 0.336]
  end: [0.717, 0.396]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 20.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.802, 1.198]
