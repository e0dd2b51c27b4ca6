task: shape_formation
id: t6_13
tier: 6
seed: 7600014
reference: {answer: '[{"box": "green_2", "place": [0.5971, 0.407]}, {"box": "blue_1", "place": [0.3857,
    0.1779]}, {"box": "red_2", "place": [1.089, 0.4792]}, {"box": "blue_3", "place": [0.2615, 0.1545]},
    {"box": "green_5", "place": [0.4876, 0.4262]}, {"box": "blue_2", "place": [0.221, 0.369]}, {"box":
    "red_5", "place": [0.9392, 0.6141]}, {"box": "red_3", "place": [1.1397, 0.593]}, {"box": "blue_4",
    "place": [0.3036, 0.2734]}, {"box": "red_4", "place": [0.9651, 0.4922]}, {"box": "green_6", "place":
    [0.6784, 0.5898]}, {"box": "red_1", "place": [1.0471, 0.6764]}, {"box": "blue_6", "place": [0.1789,
    0.2498]}, {"box": "green_4", "place": [0.4763, 0.5615]}, {"box": "green_3", "place": [0.5689, 0.609]},
    {"box": "green_1", "place": [0.6897, 0.4545]}, {"box": "blue_5", "place": [0.1373, 0.1311]}]', cost: 21.53631,
  lower_bound: 16.48183, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0467}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.965, 0.679]
  red_2:
    color: red
    position: [0.545, 0.181]
  red_3:
    color: red
    position: [1.012, 0.508]
  red_4:
    color: red
    position: [0.521, 0.278]
  red_5:
    color: red
    position: [0.387, 0.358]
  blue_1:
    color: blue
    position: [1.097, 0.225]
  blue_2:
    color: blue
    position: [0.418, 0.506]
  blue_3:
    color: blue
    position: [1.055, 0.411]
  blue_4:
    color: blue
    position: [1.042, 0.64]
  blue_5:
    color: blue
    position: [1.118, 0.098]
  blue_6:
    color: blue
    position: [1.136, 0.709]
  green_1:
    color: green
    position: [1.023, 0.27]
  green_2:
    color: green
    position: [0.985, 0.137]
  green_3:
    color: green
    position: [0.728, 0.497]
  green_4:
    color: green
    position: [0.063, 0.353]
  green_5:
    color: green
    position: [0.218, 0.021]
  green_6:
    color: green
    position: [0.98, 0.4]
bowls:
  bowl_1:
    center: [0.244, 0.516]
    radius: 0.047
  bowl_2:
    center: [0.933, 0.325]
    radius: 0.053
  bowl_3:
    center: [0.79, 0.143]
    radius: 0.045
  bowl_4:
    center: [0.179, 0.68]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [1.036, 0.571]
  radius: 0.106
- type: polygon
  color: blue
  vertices:
  - [0.221, 0.369]
  - [0.137, 0.131]
  - [0.386, 0.178]
- type: polygon
  color: green
  vertices:
  - [0.49, 0.398]
  - [0.693, 0.415]
  - [0.676, 0.618]
  - [0.473, 0.601]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
