task: shape_formation
id: t5_02
tier: 5
seed: 7500003
reference: {answer: '[{"box": "blue_2", "place": [0.2972, 0.3834]}, {"box": "blue_1", "place": [0.1818,
    0.4614]}, {"box": "green_2", "place": [0.5037, 0.1587]}, {"box": "red_2", "place": [0.8732, 0.4634]},
    {"box": "red_3", "place": [0.9754, 0.458]}, {"box": "green_3", "place": [0.483, 0.044]}, {"box": "red_4",
    "place": [1.012, 0.5535]}, {"box": "blue_3", "place": [0.3902, 0.5726]}, {"box": "green_4", "place":
    [0.545, 0.388]}, {"box": "red_5", "place": [0.8468, 0.5622]}, {"box": "blue_6", "place": [0.2748,
    0.6506]}, {"box": "blue_4", "place": [0.1914, 0.5635]}, {"box": "green_1", "place": [0.5243, 0.2733]},
    {"box": "blue_5", "place": [0.3806, 0.4705]}, {"box": "red_1", "place": [0.9326, 0.6179]}]', cost: 17.619349,
  lower_bound: 13.639944, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0168}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.086, 0.31]
  red_2:
    color: red
    position: [0.648, 0.318]
  red_3:
    color: red
    position: [0.9, 0.351]
  red_4:
    color: red
    position: [0.286, 0.109]
  red_5:
    color: red
    position: [0.719, 0.523]
  blue_1:
    color: blue
    position: [0.464, 0.132]
  blue_2:
    color: blue
    position: [0.925, 0.095]
  blue_3:
    color: blue
    position: [1.091, 0.193]
  blue_4:
    color: blue
    position: [0.232, 0.589]
  blue_5:
    color: blue
    position: [0.896, 0.183]
  blue_6:
    color: blue
    position: [0.757, 0.708]
  green_1:
    color: green
    position: [0.131, 0.57]
  green_2:
    color: green
    position: [0.238, 0.46]
  green_3:
    color: green
    position: [0.954, 0.228]
  green_4:
    color: green
    position: [0.389, 0.423]
bowls:
  bowl_1:
    center: [0.699, 0.216]
    radius: 0.057
  bowl_2:
    center: [0.397, 0.313]
    radius: 0.056
  bowl_3:
    center: [0.209, 0.231]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.928, 0.531]
  radius: 0.087
- type: polygon
  color: blue
  vertices:
  - [0.141, 0.489]
  - [0.314, 0.372]
  - [0.431, 0.545]
  - [0.258, 0.662]
- type: line
  color: green
  start: [0.483, 0.044]
  end: [0.545, 0.388]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
