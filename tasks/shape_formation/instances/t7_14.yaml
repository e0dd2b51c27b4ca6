task: shape_formation
id: t7_14
tier: 7
seed: 7700015
reference: {answer: '[{"box": "red_2", "place": [0.9995532155906305, 0.09313906578900892]}, {"box": "green_3",
    "place": [0.8848, 0.4922]}, {"box": "blue_5", "place": [0.2412180815370882, 0.46679855363050415]},
    {"box": "yellow_4", "place": [0.269, 0.11199999999999999]}, {"box": "green_1", "place": [0.7758666666666667,
    0.45753333333333335]}, {"box": "green_2", "place": [0.7245333333333334, 0.5728666666666666]}, {"box":
    "yellow_3", "place": [0.3756666666666667, 0.172]}, {"box": "red_5", "place": [0.927, 0.193]}, {"box":
    "yellow_1", "place": [0.48233333333333334, 0.23199999999999998]}, {"box": "blue_1", "place": [0.3081270610227418,
    0.34546361321995334]}, {"box": "red_3", "place": [1.1169467844093695, 0.2547174514907097]}, {"box":
    "red_4", "place": [1.1169467844093695, 0.13128254850929022]}, {"box": "yellow_2", "place": [0.589,
    0.292]}, {"box": "green_6", "place": [0.9334666666666667, 0.5691333333333334]}, {"box": "blue_6",
    "place": [0.4508128817621525, 0.5580884823610499]}, {"box": "blue_2", "place": [0.33338067648928915,
    0.5726993355273078]}, {"box": "blue_4", "place": [0.1948527887717536, 0.5756999395933916]}, {"box":
    "green_5", "place": [0.7731999999999999, 0.6497999999999999]}, {"box": "green_4", "place": [0.8821333333333333,
    0.6844666666666667]}, {"box": "blue_3", "place": [0.3792299136383352, 0.4394509757502478]}, {"box":
    "red_1", "place": [0.9995532155906306, 0.29286093421099113]}]', cost: 23.474887, lower_bound: 20.82368,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.754}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.439, 0.502]
  red_2:
    color: red
    position: [0.624, 0.039]
  red_3:
    color: red
    position: [0.256, 0.324]
  red_4:
    color: red
    position: [1.142, 0.055]
  red_5:
    color: red
    position: [0.359, 0.078]
  blue_1:
    color: blue
    position: [0.247, 0.272]
  blue_2:
    color: blue
    position: [0.365, 0.642]
  blue_3:
    color: blue
    position: [1.161, 0.446]
  blue_4:
    color: blue
    position: [0.397, 0.759]
  blue_5:
    color: blue
    position: [0.928, 0.489]
  blue_6:
    color: blue
    position: [1.111, 0.654]
  green_1:
    color: green
    position: [0.319, 0.171]
  green_2:
    color: green
    position: [0.594, 0.554]
  green_3:
    color: green
    position: [0.615, 0.297]
  green_4:
    color: green
    position: [0.688, 0.694]
  green_5:
    color: green
    position: [0.205, 0.663]
  green_6:
    color: green
    position: [0.182, 0.327]
  yellow_1:
    color: yellow
    position: [0.527, 0.311]
  yellow_2:
    color: yellow
    position: [1.161, 0.194]
  yellow_3:
    color: yellow
    position: [0.518, 0.577]
  yellow_4:
    color: yellow
    position: [0.178, 0.564]
bowls:
  bowl_1:
    center: [1.01, 0.436]
    radius: 0.061
  bowl_2:
    center: [0.764, 0.309]
    radius: 0.067
  bowl_3:
    center: [0.139, 0.075]
    radius: 0.053
  bowl_4:
    center: [0.75, 0.135]
    radius: 0.062
shapes:
- type: circle
  color: red
  center: [1.032, 0.193]
  radius: 0.105
- type: polygon
  color: blue
  vertices:
  - [0.181, 0.576]
  - [0.315, 0.333]
  - [0.458, 0.57]
- type: polygon
  color: green
  vertices:
  - [0.781, 0.446]
  - [0.954, 0.523]
  - [0.877, 0.696]
  - [0.704, 0.619]
- type: line
  color: yellow
  start: [0.589, 0.292]
  end: [0.269, 0.112]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 28.2
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.836, 1.164]
