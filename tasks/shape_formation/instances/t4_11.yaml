task: shape_formation
id: t4_11
tier: 4
seed: 7400012
reference: {answer: '[{"box": "blue_5", "place": [0.5257, 0.2898]}, {"box": "red_4", "place": [0.8464,
    0.293]}, {"box": "blue_6", "place": [0.7067, 0.3104]}, {"box": "blue_1", "place": [0.6545, 0.2688]},
    {"box": "red_1", "place": [0.8863, 0.17]}, {"box": "red_2", "place": [1.0157, 0.17]}, {"box": "red_3",
    "place": [0.951, 0.369]}, {"box": "blue_3", "place": [0.6602, 0.4324]}, {"box": "blue_4", "place":
    [0.5979, 0.4568]}, {"box": "blue_2", "place": [0.5153, 0.3557]}, {"box": "red_5", "place": [1.0556,
    0.293]}]', cost: 11.526531, lower_bound: 8.494779, bound_method: 'each box off its outline moved once
    (2 handling + distance to its outline band / v_max), plus home to the nearest box and the least start-to-outline
    gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0279}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.769, 0.243]
  red_2:
    color: red
    position: [0.996, 0.13]
  red_3:
    color: red
    position: [0.879, 0.439]
  red_4:
    color: red
    position: [0.207, 0.587]
  red_5:
    color: red
    position: [0.053, 0.729]
  blue_1:
    color: blue
    position: [0.644, 0.309]
  blue_2:
    color: blue
    position: [0.156, 0.777]
  blue_3:
    color: blue
    position: [0.836, 0.54]
  blue_4:
    color: blue
    position: [0.611, 0.506]
  blue_5:
    color: blue
    position: [0.565, 0.218]
  blue_6:
    color: blue
    position: [0.776, 0.447]
bowls:
  bowl_1:
    center: [0.504, 0.69]
    radius: 0.059
  bowl_2:
    center: [1.103, 0.546]
    radius: 0.064
  bowl_3:
    center: [0.879, 0.712]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [0.951, 0.259]
  radius: 0.11
- type: polygon
  color: blue
  vertices:
  - [0.634, 0.501]
  - [0.469, 0.299]
  - [0.727, 0.257]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
