task: shape_formation
id: t7_07
tier: 7
seed: 7700009
reference: {answer: '[{"box": "green_6", "place": [0.643, 0.1557]}, {"box": "red_1", "place": [0.4701,
    0.5585]}, {"box": "yellow_1", "place": [0.9057, 0.6043]}, {"box": "red_4", "place": [0.382, 0.6941]},
    {"box": "green_1", "place": [0.543, 0.299]}, {"box": "yellow_3", "place": [0.991, 0.415]}, {"box":
    "blue_3", "place": [0.3033, 0.2554]}, {"box": "red_2", "place": [0.3735, 0.5326]}, {"box": "yellow_2",
    "place": [0.9483, 0.5097]}, {"box": "green_3", "place": [0.7177, 0.293]}, {"box": "blue_1", "place":
    [0.4047, 0.3081]}, {"box": "green_2", "place": [0.649, 0.3303]}, {"box": "red_3", "place": [0.4753,
    0.6583]}, {"box": "blue_6", "place": [0.2011, 0.4593]}, {"box": "yellow_4", "place": [0.863, 0.699]},
    {"box": "blue_5", "place": [0.1724, 0.2079]}, {"box": "blue_4", "place": [0.177, 0.3221]}, {"box":
    "red_5", "place": [0.3191, 0.6164]}, {"box": "green_4", "place": [0.5743, 0.193]}, {"box": "green_5",
    "place": [0.749, 0.187]}, {"box": "blue_2", "place": [0.2978, 0.3975]}]', cost: 23.819505, lower_bound: 18.129535,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0401}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.657, 0.252]
  red_2:
    color: red
    position: [0.442, 0.022]
  red_3:
    color: red
    position: [0.862, 0.327]
  red_4:
    color: red
    position: [0.948, 0.664]
  red_5:
    color: red
    position: [0.301, 0.357]
  blue_1:
    color: blue
    position: [0.794, 0.412]
  blue_2:
    color: blue
    position: [1.162, 0.499]
  blue_3:
    color: blue
    position: [1.007, 0.468]
  blue_4:
    color: blue
    position: [0.094, 0.414]
  blue_5:
    color: blue
    position: [1.137, 0.422]
  blue_6:
    color: blue
    position: [0.28, 0.704]
  green_1:
    color: green
    position: [0.336, 0.625]
  green_2:
    color: green
    position: [0.611, 0.401]
  green_3:
    color: green
    position: [1.166, 0.745]
  green_4:
    color: green
    position: [0.233, 0.681]
  green_5:
    color: green
    position: [0.709, 0.185]
  green_6:
    color: green
    position: [0.572, 0.043]
  yellow_1:
    color: yellow
    position: [0.484, 0.634]
  yellow_2:
    color: yellow
    position: [0.622, 0.506]
  yellow_3:
    color: yellow
    position: [0.563, 0.409]
  yellow_4:
    color: yellow
    position: [0.142, 0.743]
bowls:
  bowl_1:
    center: [0.938, 0.097]
    radius: 0.057
  bowl_2:
    center: [0.285, 0.526]
    radius: 0.064
  bowl_3:
    center: [0.11, 0.528]
    radius: 0.047
  bowl_4:
    center: [0.076, 0.179]
    radius: 0.043
shapes:
- type: circle
  color: red
  center: [0.404, 0.612]
  radius: 0.085
- type: polygon
  color: blue
  vertices:
  - [0.156, 0.202]
  - [0.418, 0.297]
  - [0.204, 0.476]
- type: polygon
  color: green
  vertices:
  - [0.59, 0.14]
  - [0.749, 0.187]
  - [0.702, 0.346]
  - [0.543, 0.299]
- type: line
  color: yellow
  start: [0.863, 0.699]
  end: [0.991, 0.415]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
