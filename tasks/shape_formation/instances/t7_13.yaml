task: shape_formation
id: t7_13
tier: 7
seed: 7700015
reference: {answer: '[{"box": "red_2", "place": [1.0048, 0.0916]}, {"box": "red_5", "place": [0.9271,
    0.1875]}, {"box": "green_3", "place": [0.8867, 0.4931]}, {"box": "blue_5", "place": [0.2479, 0.4547]},
    {"box": "yellow_4", "place": [0.269, 0.112]}, {"box": "green_1", "place": [0.7767, 0.4556]}, {"box":
    "green_2", "place": [0.7254, 0.5709]}, {"box": "yellow_3", "place": [0.3757, 0.172]}, {"box": "blue_1",
    "place": [0.3148, 0.3333]}, {"box": "red_3", "place": [1.1136, 0.2591]}, {"box": "red_4", "place":
    [1.1201, 0.1358]}, {"box": "yellow_2", "place": [0.589, 0.292]}, {"box": "yellow_1", "place": [0.4823,
    0.232]}, {"box": "green_6", "place": [0.9326, 0.5711]}, {"box": "blue_6", "place": [0.458, 0.57]},
    {"box": "blue_2", "place": [0.3195, 0.573]}, {"box": "blue_4", "place": [0.181, 0.576]}, {"box": "green_5",
    "place": [0.7713, 0.6489]}, {"box": "green_4", "place": [0.8813, 0.6864]}, {"box": "blue_3", "place":
    [0.3864, 0.4513]}, {"box": "red_1", "place": [0.9944, 0.291]}]', cost: 23.397458, lower_bound: 18.178695,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0295}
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
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
