task: shape_formation
id: t6_14
tier: 6
seed: 7600015
reference: {answer: '[{"box": "red_5", "place": [0.6622, 0.4624]}, {"box": "blue_4", "place": [0.2734,
    0.2361]}, {"box": "red_3", "place": [0.5617, 0.3971]}, {"box": "green_3", "place": [1.1039, 0.5934]},
    {"box": "blue_1", "place": [0.1954, 0.2419]}, {"box": "green_1", "place": [0.9361, 0.5186]}, {"box":
    "blue_6", "place": [0.2914, 0.3746]}, {"box": "green_5", "place": [0.9454, 0.6252]}, {"box": "red_4",
    "place": [0.5114, 0.5845]}, {"box": "green_4", "place": [1.0041, 0.4768]}, {"box": "green_2", "place":
    [1.0946, 0.4868]}, {"box": "red_1", "place": [0.6312, 0.5783]}, {"box": "blue_3", "place": [0.2572,
    0.445]}, {"box": "blue_2", "place": [0.1282, 0.3915]}, {"box": "red_2", "place": [0.4685, 0.4726]},
    {"box": "blue_5", "place": [0.0844, 0.3268]}, {"box": "green_6", "place": [1.0359, 0.6352]}]', cost: 20.686029,
  lower_bound: 16.483349, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0256}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.719, 0.745]
  red_2:
    color: red
    position: [0.034, 0.11]
  red_3:
    color: red
    position: [0.216, 0.19]
  red_4:
    color: red
    position: [0.555, 0.776]
  red_5:
    color: red
    position: [0.796, 0.047]
  blue_1:
    color: blue
    position: [1.077, 0.67]
  blue_2:
    color: blue
    position: [0.103, 0.533]
  blue_3:
    color: blue
    position: [0.315, 0.635]
  blue_4:
    color: blue
    position: [0.691, 0.421]
  blue_5:
    color: blue
    position: [0.039, 0.614]
  blue_6:
    color: blue
    position: [0.888, 0.74]
  green_1:
    color: green
    position: [0.119, 0.239]
  green_2:
    color: green
    position: [1.169, 0.279]
  green_3:
    color: green
    position: [0.506, 0.387]
  green_4:
    color: green
    position: [0.424, 0.324]
  green_5:
    color: green
    position: [0.246, 0.367]
  green_6:
    color: green
    position: [0.055, 0.281]
bowls:
  bowl_1:
    center: [0.842, 0.649]
    radius: 0.062
  bowl_2:
    center: [0.331, 0.169]
    radius: 0.054
  bowl_3:
    center: [0.908, 0.055]
    radius: 0.051
  bowl_4:
    center: [0.811, 0.414]
    radius: 0.062
shapes:
- type: circle
  color: red
  center: [0.567, 0.499]
  radius: 0.102
- type: polygon
  color: blue
  vertices:
  - [0.267, 0.187]
  - [0.303, 0.464]
  - [0.045, 0.357]
- type: polygon
  color: green
  vertices:
  - [1.107, 0.629]
  - [0.947, 0.643]
  - [0.933, 0.483]
  - [1.093, 0.469]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
