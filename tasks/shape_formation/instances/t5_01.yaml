task: shape_formation
id: t5_01
tier: 5
seed: 7500002
reference: {answer: '[{"box": "green_4", "place": [0.597, 0.627]}, {"box": "red_1", "place": [0.2756,
    0.5042]}, {"box": "blue_5", "place": [0.595, 0.166]}, {"box": "green_2", "place": [0.4837, 0.6183]},
    {"box": "red_5", "place": [0.3825, 0.507]}, {"box": "blue_2", "place": [0.671, 0.2367]}, {"box": "red_2",
    "place": [0.3334, 0.341]}, {"box": "green_1", "place": [0.257, 0.601]}, {"box": "red_4", "place":
    [0.2452, 0.4016]}, {"box": "green_3", "place": [0.3703, 0.6097]}, {"box": "red_3", "place": [0.4183,
    0.4062]}, {"box": "blue_6", "place": [0.6657, 0.09]}, {"box": "blue_3", "place": [0.7443, 0.234]},
    {"box": "blue_1", "place": [0.815, 0.158]}, {"box": "blue_4", "place": [0.739, 0.0873]}]', cost: 16.595184,
  lower_bound: 12.678812, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0209}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.621, 0.697]
  red_2:
    color: red
    position: [0.364, 0.035]
  red_3:
    color: red
    position: [0.546, 0.347]
  red_4:
    color: red
    position: [0.098, 0.363]
  red_5:
    color: red
    position: [0.914, 0.558]
  blue_1:
    color: blue
    position: [1.171, 0.341]
  blue_2:
    color: blue
    position: [0.406, 0.577]
  blue_3:
    color: blue
    position: [0.79, 0.245]
  blue_4:
    color: blue
    position: [0.888, 0.105]
  blue_5:
    color: blue
    position: [0.209, 0.442]
  blue_6:
    color: blue
    position: [0.285, 0.237]
  green_1:
    color: green
    position: [0.052, 0.208]
  green_2:
    color: green
    position: [0.496, 0.244]
  green_3:
    color: green
    position: [0.058, 0.041]
  green_4:
    color: green
    position: [0.786, 0.136]
bowls:
  bowl_1:
    center: [0.464, 0.134]
    radius: 0.05
  bowl_2:
    center: [0.873, 0.304]
    radius: 0.055
  bowl_3:
    center: [0.652, 0.521]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.331, 0.432]
  radius: 0.091
- type: polygon
  color: blue
  vertices:
  - [0.815, 0.158]
  - [0.709, 0.272]
  - [0.595, 0.166]
  - [0.701, 0.052]
- type: line
  color: green
  start: [0.597, 0.627]
  end: [0.257, 0.601]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
