task: shape_formation
id: t4_03
tier: 4
seed: 7400004
reference: {answer: '[{"box": "red_1", "place": [0.6428, 0.2012]}, {"box": "blue_2", "place": [0.7999,
    0.2602]}, {"box": "blue_1", "place": [0.8342, 0.2083]}, {"box": "blue_4", "place": [0.9113, 0.2719]},
    {"box": "red_4", "place": [0.6121, 0.3947]}, {"box": "blue_5", "place": [0.7829, 0.3588]}, {"box":
    "blue_6", "place": [0.9387, 0.3272]}, {"box": "red_3", "place": [0.6977, 0.3091]}, {"box": "red_2",
    "place": [0.5232, 0.2202]}, {"box": "red_5", "place": [0.5042, 0.3398]}, {"box": "blue_3", "place":
    [0.8449, 0.3621]}]', cost: 11.878668, lower_bound: 7.63562, bound_method: 'each box off its outline
    moved once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the
    least start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt,
  seconds: 0.0155}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.659, 0.209]
  red_2:
    color: red
    position: [0.467, 0.276]
  red_3:
    color: red
    position: [1.125, 0.688]
  red_4:
    color: red
    position: [0.862, 0.634]
  red_5:
    color: red
    position: [0.198, 0.465]
  blue_1:
    color: blue
    position: [0.837, 0.202]
  blue_2:
    color: blue
    position: [0.634, 0.313]
  blue_3:
    color: blue
    position: [0.053, 0.771]
  blue_4:
    color: blue
    position: [1.01, 0.026]
  blue_5:
    color: blue
    position: [0.452, 0.547]
  blue_6:
    color: blue
    position: [0.902, 0.526]
bowls:
  bowl_1:
    center: [0.434, 0.051]
    radius: 0.047
  bowl_2:
    center: [0.692, 0.722]
    radius: 0.047
  bowl_3:
    center: [0.264, 0.255]
    radius: 0.068
shapes:
- type: circle
  color: red
  center: [0.596, 0.293]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.966, 0.317]
  - [0.778, 0.387]
  - [0.812, 0.19]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
