task: shape_formation
id: t5_19
tier: 5
seed: 7500020
reference: {answer: '[{"box": "green_4", "place": [0.743, 0.137]}, {"box": "green_2", "place": [0.6437,
    0.2177]}, {"box": "green_1", "place": [0.5443, 0.2983]}, {"box": "red_4", "place": [0.7268, 0.3987]},
    {"box": "blue_3", "place": [0.336, 0.289]}, {"box": "red_1", "place": [0.8466, 0.3925]}, {"box": "blue_2",
    "place": [0.2153, 0.231]}, {"box": "blue_1", "place": [0.126, 0.2623]}, {"box": "red_3", "place":
    [0.7963, 0.5799]}, {"box": "blue_5", "place": [0.1887, 0.441]}, {"box": "blue_4", "place": [0.068,
    0.383]}, {"box": "green_3", "place": [0.445, 0.379]}, {"box": "red_5", "place": [0.6958, 0.5146]},
    {"box": "red_2", "place": [0.8895, 0.5044]}, {"box": "blue_6", "place": [0.278, 0.4097]}]', cost: 16.621229,
  lower_bound: 13.144171, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.011}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.223, 0.189]
  red_2:
    color: red
    position: [1.076, 0.353]
  red_3:
    color: red
    position: [0.132, 0.494]
  red_4:
    color: red
    position: [0.66, 0.423]
  red_5:
    color: red
    position: [0.369, 0.492]
  blue_1:
    color: blue
    position: [0.039, 0.086]
  blue_2:
    color: blue
    position: [1.051, 0.058]
  blue_3:
    color: blue
    position: [0.872, 0.382]
  blue_4:
    color: blue
    position: [0.229, 0.513]
  blue_5:
    color: blue
    position: [0.778, 0.675]
  blue_6:
    color: blue
    position: [1.069, 0.554]
  green_1:
    color: green
    position: [0.635, 0.295]
  green_2:
    color: green
    position: [0.86, 0.206]
  green_3:
    color: green
    position: [0.056, 0.613]
  green_4:
    color: green
    position: [0.89, 0.157]
bowls:
  bowl_1:
    center: [0.697, 0.584]
    radius: 0.043
  bowl_2:
    center: [0.13, 0.161]
    radius: 0.062
  bowl_3:
    center: [0.554, 0.132]
    radius: 0.045
shapes:
- type: circle
  color: red
  center: [0.791, 0.478]
  radius: 0.102
- type: polygon
  color: blue
  vertices:
  - [0.336, 0.289]
  - [0.249, 0.47]
  - [0.068, 0.383]
  - [0.155, 0.202]
- type: line
  color: green
  start: [0.743, 0.137]
  end: [0.445, 0.379]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
