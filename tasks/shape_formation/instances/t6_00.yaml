task: shape_formation
id: t6_00
tier: 6
seed: 7600001
reference: {answer: '[{"box": "green_3", "place": [0.3957, 0.511]}, {"box": "blue_1", "place": [0.889,
    0.487]}, {"box": "red_4", "place": [0.6063, 0.2884]}, {"box": "blue_3", "place": [1.124, 0.416]},
    {"box": "green_6", "place": [0.431, 0.5803]}, {"box": "green_1", "place": [0.397, 0.685]}, {"box":
    "red_5", "place": [0.5334, 0.4412]}, {"box": "blue_2", "place": [1.0065, 0.4515]}, {"box": "green_4",
    "place": [0.2923, 0.651]}, {"box": "red_2", "place": [0.4575, 0.3692]}, {"box": "green_5", "place":
    [0.291, 0.477]}, {"box": "red_3", "place": [0.5025, 0.2748]}, {"box": "green_2", "place": [0.257,
    0.5817]}, {"box": "blue_4", "place": [0.917, 0.3675]}, {"box": "red_1", "place": [0.6253, 0.3913]},
    {"box": "blue_6", "place": [0.945, 0.248]}, {"box": "blue_5", "place": [1.0345, 0.332]}]', cost: 20.032432,
  lower_bound: 15.830929, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0174}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.914, 0.538]
  red_2:
    color: red
    position: [0.055, 0.552]
  red_3:
    color: red
    position: [0.194, 0.289]
  red_4:
    color: red
    position: [0.979, 0.542]
  red_5:
    color: red
    position: [0.305, 0.576]
  blue_1:
    color: blue
    position: [0.493, 0.546]
  blue_2:
    color: blue
    position: [0.745, 0.453]
  blue_3:
    color: blue
    position: [0.533, 0.401]
  blue_4:
    color: blue
    position: [0.036, 0.194]
  blue_5:
    color: blue
    position: [0.955, 0.109]
  blue_6:
    color: blue
    position: [0.115, 0.102]
  green_1:
    color: green
    position: [0.66, 0.678]
  green_2:
    color: green
    position: [0.149, 0.166]
  green_3:
    color: green
    position: [0.65, 0.053]
  green_4:
    color: green
    position: [0.987, 0.649]
  green_5:
    color: green
    position: [0.27, 0.253]
  green_6:
    color: green
    position: [1.073, 0.513]
bowls:
  bowl_1:
    center: [1.133, 0.299]
    radius: 0.052
  bowl_2:
    center: [0.056, 0.723]
    radius: 0.04
  bowl_3:
    center: [0.481, 0.694]
    radius: 0.054
  bowl_4:
    center: [0.506, 0.179]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.545, 0.353]
  radius: 0.089
- type: polygon
  color: blue
  vertices:
  - [0.889, 0.487]
  - [0.945, 0.248]
  - [1.124, 0.416]
- type: polygon
  color: green
  vertices:
  - [0.448, 0.528]
  - [0.397, 0.685]
  - [0.24, 0.634]
  - [0.291, 0.477]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
