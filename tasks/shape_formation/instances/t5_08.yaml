task: shape_formation
id: t5_08
tier: 5
seed: 7500009
reference: {answer: '[{"box": "blue_3", "place": [1.0075333333333334, 0.1264]}, {"box": "blue_6", "place":
    [0.8951333333333333, 0.2976]}, {"box": "red_3", "place": [0.7981714483287248, 0.45744566212717164]},
    {"box": "blue_4", "place": [0.9904666666666667, 0.3916]}, {"box": "red_5", "place": [0.7739061911491413,
    0.5519525991503905]}, {"box": "blue_5", "place": [1.0846, 0.31520000000000004]}, {"box": "blue_1",
    "place": [1.1028666666666667, 0.22040000000000004]}, {"box": "green_1", "place": [0.568, 0.191]},
    {"box": "green_3", "place": [0.44399999999999995, 0.19166666666666668]}, {"box": "green_4", "place":
    [0.32, 0.19233333333333333]}, {"box": "green_2", "place": [0.196, 0.193]}, {"box": "red_4", "place":
    [0.6406075976263236, 0.46735873936531713]}, {"box": "red_2", "place": [0.7157883868790669, 0.40516378154045346]},
    {"box": "red_1", "place": [0.6765263760167433, 0.5580792178166673]}, {"box": "blue_2", "place": [0.9134,
    0.20279999999999998]}]', cost: 16.275519, lower_bound: 15.365912, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 0.5924}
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
t_max: 19.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.808, 1.192]
