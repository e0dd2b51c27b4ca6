task: shape_formation
id: t7_17
tier: 7
seed: 7700020
reference: {answer: '[{"box": "yellow_4", "place": [0.73, 0.147]}, {"box": "blue_6", "place": [0.6293,
    0.5727]}, {"box": "yellow_3", "place": [0.9913, 0.0923]}, {"box": "red_1", "place": [0.4297, 0.2163]},
    {"box": "green_4", "place": [0.7471, 0.3329]}, {"box": "blue_3", "place": [0.5347, 0.5146]}, {"box":
    "yellow_2", "place": [0.8607, 0.1197]}, {"box": "blue_4", "place": [0.7275, 0.638]}, {"box": "green_6",
    "place": [0.8035, 0.4769]}, {"box": "green_2", "place": [0.8729, 0.4331]}, {"box": "green_5", "place":
    [0.9038, 0.3511]}, {"box": "yellow_1", "place": [1.122, 0.065]}, {"box": "green_1", "place": [0.8165,
    0.2891]}, {"box": "blue_5", "place": [0.6311, 0.6907]}, {"box": "green_3", "place": [0.7162, 0.4149]},
    {"box": "red_2", "place": [0.4033, 0.326]}, {"box": "blue_2", "place": [0.5254, 0.7428]}, {"box":
    "red_3", "place": [0.2908, 0.3349]}, {"box": "red_4", "place": [0.2477, 0.2306]}, {"box": "red_5",
    "place": [0.3335, 0.1573]}, {"box": "blue_1", "place": [0.5277, 0.6322]}]', cost: 23.117955, lower_bound: 17.994815,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0389}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.964, 0.34]
  red_2:
    color: red
    position: [0.659, 0.334]
  red_3:
    color: red
    position: [0.177, 0.474]
  red_4:
    color: red
    position: [0.061, 0.387]
  red_5:
    color: red
    position: [0.149, 0.04]
  blue_1:
    color: blue
    position: [0.377, 0.08]
  blue_2:
    color: blue
    position: [0.122, 0.294]
  blue_3:
    color: blue
    position: [0.728, 0.046]
  blue_4:
    color: blue
    position: [1.116, 0.104]
  blue_5:
    color: blue
    position: [0.858, 0.296]
  blue_6:
    color: blue
    position: [0.81, 0.175]
  green_1:
    color: green
    position: [1.063, 0.071]
  green_2:
    color: green
    position: [1.172, 0.757]
  green_3:
    color: green
    position: [0.358, 0.528]
  green_4:
    color: green
    position: [0.407, 0.295]
  green_5:
    color: green
    position: [0.97, 0.499]
  green_6:
    color: green
    position: [0.768, 0.666]
  yellow_1:
    color: yellow
    position: [1.038, 0.308]
  yellow_2:
    color: yellow
    position: [0.197, 0.632]
  yellow_3:
    color: yellow
    position: [0.584, 0.726]
  yellow_4:
    color: yellow
    position: [0.626, 0.101]
bowls:
  bowl_1:
    center: [0.216, 0.304]
    radius: 0.05
  bowl_2:
    center: [0.136, 0.73]
    radius: 0.064
  bowl_3:
    center: [0.514, 0.405]
    radius: 0.051
  bowl_4:
    center: [0.963, 0.207]
    radius: 0.042
shapes:
- type: circle
  color: red
  center: [0.341, 0.253]
  radius: 0.096
- type: polygon
  color: blue
  vertices:
  - [0.521, 0.745]
  - [0.535, 0.51]
  - [0.732, 0.641]
- type: polygon
  color: green
  vertices:
  - [0.698, 0.402]
  - [0.791, 0.271]
  - [0.922, 0.364]
  - [0.829, 0.495]
- type: line
  color: yellow
  start: [1.122, 0.065]
  end: [0.73, 0.147]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
