task: shape_formation
id: t5_08
tier: 5
seed: 7500009
reference: {answer: '[{"box": "blue_3", "place": [1.0119, 0.1307]}, {"box": "blue_6", "place": [0.8908,
    0.2933]}, {"box": "red_3", "place": [0.7999, 0.4624]}, {"box": "blue_4", "place": [0.9861, 0.3873]},
    {"box": "red_5", "place": [0.7698, 0.5551]}, {"box": "blue_5", "place": [1.0803, 0.3196]}, {"box":
    "blue_1", "place": [1.1072, 0.2247]}, {"box": "green_1", "place": [0.568, 0.191]}, {"box": "green_3",
    "place": [0.444, 0.1917]}, {"box": "green_4", "place": [0.32, 0.1923]}, {"box": "green_2", "place":
    [0.196, 0.193]}, {"box": "red_4", "place": [0.6421, 0.4624]}, {"box": "red_2", "place": [0.721, 0.405]},
    {"box": "red_1", "place": [0.6722, 0.5551]}, {"box": "blue_2", "place": [0.9177, 0.1984]}]', cost: 16.273831,
  lower_bound: 12.293471, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0414}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.155, 0.763]
  red_2:
    color: red
    position: [0.697, 0.479]
  red_3:
    color: red
    position: [0.946, 0.407]
  red_4:
    color: red
    position: [0.036, 0.166]
  red_5:
    color: red
    position: [1.039, 0.732]
  blue_1:
    color: blue
    position: [1.152, 0.429]
  blue_2:
    color: blue
    position: [0.439, 0.656]
  blue_3:
    color: blue
    position: [0.616, 0.346]
  blue_4:
    color: blue
    position: [0.814, 0.562]
  blue_5:
    color: blue
    position: [0.988, 0.738]
  blue_6:
    color: blue
    position: [0.853, 0.335]
  green_1:
    color: green
    position: [1.106, 0.268]
  green_2:
    color: green
    position: [0.148, 0.527]
  green_3:
    color: green
    position: [0.683, 0.26]
  green_4:
    color: green
    position: [0.226, 0.388]
bowls:
  bowl_1:
    center: [0.051, 0.435]
    radius: 0.05
  bowl_2:
    center: [0.082, 0.048]
    radius: 0.043
  bowl_3:
    center: [0.31, 0.617]
    radius: 0.051
shapes:
- type: circle
  color: red
  center: [0.721, 0.488]
  radius: 0.083
- type: polygon
  color: blue
  vertices:
  - [0.998, 0.117]
  - [1.141, 0.258]
  - [1.0, 0.401]
  - [0.857, 0.26]
- type: line
  color: green
  start: [0.568, 0.191]
  end: [0.196, 0.193]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
