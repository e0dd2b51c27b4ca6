task: shape_formation
id: t7_05
tier: 7
seed: 7700007
reference: {answer: '[{"box": "blue_5", "place": [0.377, 0.55]}, {"box": "blue_4", "place": [0.493, 0.546]},
    {"box": "red_2", "place": [0.2293, 0.4368]}, {"box": "yellow_3", "place": [0.467, 0.435]}, {"box":
    "green_4", "place": [0.7527, 0.5017]}, {"box": "red_5", "place": [0.1319, 0.2868]}, {"box": "blue_2",
    "place": [0.261, 0.554]}, {"box": "yellow_4", "place": [0.4163, 0.3437]}, {"box": "yellow_1", "place":
    [0.315, 0.161]}, {"box": "green_6", "place": [0.9193, 0.5377]}, {"box": "red_4", "place": [0.2387,
    0.2582]}, {"box": "green_5", "place": [0.872, 0.353]}, {"box": "green_2", "place": [0.9373, 0.4543]},
    {"box": "blue_1", "place": [0.4385, 0.6485]}, {"box": "blue_6", "place": [0.384, 0.751]}, {"box":
    "green_3", "place": [0.818, 0.603]}, {"box": "red_1", "place": [0.2989, 0.3509]}, {"box": "yellow_2",
    "place": [0.3657, 0.2523]}, {"box": "green_1", "place": [0.7707, 0.4183]}, {"box": "blue_3", "place":
    [0.3225, 0.6525]}, {"box": "red_3", "place": [0.1262, 0.3972]}]', cost: 23.951661, lower_bound: 17.788518,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0494}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.173, 0.664]
  red_2:
    color: red
    position: [0.667, 0.544]
  red_3:
    color: red
    position: [0.326, 0.696]
  red_4:
    color: red
    position: [0.743, 0.288]
  red_5:
    color: red
    position: [0.702, 0.362]
  blue_1:
    color: blue
    position: [1.128, 0.657]
  blue_2:
    color: blue
    position: [0.059, 0.229]
  blue_3:
    color: blue
    position: [1.11, 0.119]
  blue_4:
    color: blue
    position: [0.595, 0.48]
  blue_5:
    color: blue
    position: [0.704, 0.069]
  blue_6:
    color: blue
    position: [0.49, 0.767]
  green_1:
    color: green
    position: [0.473, 0.216]
  green_2:
    color: green
    position: [1.092, 0.044]
  green_3:
    color: green
    position: [0.558, 0.63]
  green_4:
    color: green
    position: [0.702, 0.447]
  green_5:
    color: green
    position: [0.73, 0.142]
  green_6:
    color: green
    position: [0.515, 0.073]
  yellow_1:
    color: yellow
    position: [0.841, 0.082]
  yellow_2:
    color: yellow
    position: [0.271, 0.417]
  yellow_3:
    color: yellow
    position: [0.381, 0.428]
  yellow_4:
    color: yellow
    position: [0.404, 0.356]
bowls:
  bowl_1:
    center: [0.824, 0.683]
    radius: 0.05
  bowl_2:
    center: [1.126, 0.494]
    radius: 0.066
  bowl_3:
    center: [0.976, 0.257]
    radius: 0.058
  bowl_4:
    center: [0.161, 0.094]
    radius: 0.055
shapes:
- type: circle
  color: red
  center: [0.205, 0.346]
  radius: 0.094
- type: polygon
  color: blue
  vertices:
  - [0.261, 0.554]
  - [0.493, 0.546]
  - [0.384, 0.751]
- type: polygon
  color: green
  vertices:
  - [0.872, 0.353]
  - [0.97, 0.505]
  - [0.818, 0.603]
  - [0.72, 0.451]
- type: line
  color: yellow
  start: [0.467, 0.435]
  end: [0.315, 0.161]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
