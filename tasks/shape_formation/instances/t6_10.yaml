task: shape_formation
id: t6_10
tier: 6
seed: 7600011
reference: {answer: '[{"box": "green_2", "place": [0.2822, 0.1076]}, {"box": "green_4", "place": [0.2363,
    0.0458]}, {"box": "blue_2", "place": [0.9941, 0.2894]}, {"box": "green_1", "place": [0.2751, 0.2062]},
    {"box": "green_6", "place": [0.1677, 0.2082]}, {"box": "green_5", "place": [0.1218, 0.1464]}, {"box":
    "green_3", "place": [0.1289, 0.0478]}, {"box": "blue_1", "place": [1.1226, 0.2429]}, {"box": "red_4",
    "place": [0.4625, 0.3215]}, {"box": "red_3", "place": [0.4161, 0.4126]}, {"box": "blue_4", "place":
    [0.9944, 0.4282]}, {"box": "red_1", "place": [0.5795, 0.4385]}, {"box": "red_2", "place": [0.5635,
    0.3375]}, {"box": "blue_5", "place": [0.8899, 0.3402]}, {"box": "blue_6", "place": [1.1145, 0.3585]},
    {"box": "blue_3", "place": [1.0905, 0.493]}, {"box": "red_5", "place": [0.4884, 0.4849]}]', cost: 18.332095,
  lower_bound: 14.65112, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0502}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.99, 0.372]
  red_2:
    color: red
    position: [0.642, 0.314]
  red_3:
    color: red
    position: [0.5, 0.392]
  red_4:
    color: red
    position: [0.96, 0.081]
  red_5:
    color: red
    position: [1.136, 0.748]
  blue_1:
    color: blue
    position: [0.054, 0.119]
  blue_2:
    color: blue
    position: [0.316, 0.173]
  blue_3:
    color: blue
    position: [0.828, 0.724]
  blue_4:
    color: blue
    position: [0.473, 0.561]
  blue_5:
    color: blue
    position: [0.611, 0.393]
  blue_6:
    color: blue
    position: [0.769, 0.436]
  green_1:
    color: green
    position: [1.036, 0.259]
  green_2:
    color: green
    position: [0.779, 0.207]
  green_3:
    color: green
    position: [0.025, 0.231]
  green_4:
    color: green
    position: [0.384, 0.061]
  green_5:
    color: green
    position: [0.11, 0.188]
  green_6:
    color: green
    position: [0.182, 0.469]
bowls:
  bowl_1:
    center: [0.121, 0.617]
    radius: 0.063
  bowl_2:
    center: [0.768, 0.552]
    radius: 0.051
  bowl_3:
    center: [1.129, 0.048]
    radius: 0.046
  bowl_4:
    center: [0.659, 0.148]
    radius: 0.054
shapes:
- type: circle
  color: red
  center: [0.502, 0.399]
  radius: 0.087
- type: polygon
  color: blue
  vertices:
  - [0.879, 0.331]
  - [1.136, 0.238]
  - [1.088, 0.507]
- type: polygon
  color: green
  vertices:
  - [0.123, 0.209]
  - [0.12, 0.048]
  - [0.281, 0.045]
  - [0.284, 0.206]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
