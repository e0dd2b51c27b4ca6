task: shape_formation
id: t5_06
tier: 5
seed: 7500007
reference: {answer: '[{"box": "red_2", "place": [0.47744903269868183, 0.3970414300157281]}, {"box": "blue_5",
    "place": [0.8088, 0.6364]}, {"box": "blue_6", "place": [0.6496, 0.5201333333333333]}, {"box": "red_1",
    "place": [0.5312508966248755, 0.4949066571886089]}, {"box": "blue_3", "place": [0.7432000000000001,
    0.4496]}, {"box": "green_4", "place": [0.252, 0.287]}, {"box": "green_3", "place": [0.282, 0.15300000000000002]},
    {"box": "green_2", "place": [0.222, 0.42100000000000004]}, {"box": "red_5", "place": [0.36774798039496587,
    0.41796802493677465]}, {"box": "red_3", "place": [0.4548012248856439, 0.5763172888192254]}, {"box":
    "green_1", "place": [0.192, 0.555]}, {"box": "red_4", "place": [0.353750865395833, 0.5287665990396629]},
    {"box": "blue_1", "place": [0.7156, 0.6314666666666666]}, {"box": "blue_2", "place": [0.9024000000000001,
    0.5658666666666667]}, {"box": "blue_4", "place": [0.8364, 0.4545333333333333]}]', cost: 14.667068,
  lower_bound: 13.747301, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 0.1207}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.756, 0.483]
  red_2:
    color: red
    position: [0.604, 0.224]
  red_3:
    color: red
    position: [0.503, 0.571]
  red_4:
    color: red
    position: [0.194, 0.604]
  red_5:
    color: red
    position: [0.195, 0.526]
  blue_1:
    color: blue
    position: [0.149, 0.631]
  blue_2:
    color: blue
    position: [1.077, 0.775]
  blue_3:
    color: blue
    position: [0.41, 0.354]
  blue_4:
    color: blue
    position: [1.172, 0.378]
  blue_5:
    color: blue
    position: [0.41, 0.513]
  blue_6:
    color: blue
    position: [0.633, 0.507]
  green_1:
    color: green
    position: [0.374, 0.589]
  green_2:
    color: green
    position: [0.141, 0.497]
  green_3:
    color: green
    position: [0.281, 0.215]
  green_4:
    color: green
    position: [1.119, 0.449]
bowls:
  bowl_1:
    center: [1.043, 0.203]
    radius: 0.056
  bowl_2:
    center: [0.149, 0.143]
    radius: 0.056
  bowl_3:
    center: [0.908, 0.662]
    radius: 0.067
shapes:
- type: circle
  color: red
  center: [0.437, 0.483]
  radius: 0.095
- type: polygon
  color: blue
  vertices:
  - [0.643, 0.509]
  - [0.81, 0.41]
  - [0.909, 0.577]
  - [0.742, 0.676]
- type: line
  color: green
  start: [0.192, 0.555]
  end: [0.282, 0.153]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 17.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.832, 1.168]
