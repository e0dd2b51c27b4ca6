task: shape_formation
id: t5_09
tier: 5
seed: 7500010
reference: {answer: '[{"box": "blue_4", "place": [0.251, 0.267]}, {"box": "red_3", "place": [0.7726, 0.2877]},
    {"box": "green_2", "place": [0.585, 0.624]}, {"box": "green_4", "place": [0.317, 0.6707]}, {"box":
    "green_3", "place": [0.451, 0.6473]}, {"box": "blue_3", "place": [0.267, 0.529]}, {"box": "blue_1",
    "place": [0.1733, 0.4593]}, {"box": "blue_2", "place": [0.1443, 0.3577]}, {"box": "red_5", "place":
    [0.7251, 0.0898]}, {"box": "red_4", "place": [0.8505, 0.0996]}, {"box": "green_1", "place": [0.183,
    0.694]}, {"box": "blue_6", "place": [0.3447, 0.3367]}, {"box": "red_2", "place": [0.677, 0.206]},
    {"box": "red_1", "place": [0.8799, 0.2219]}, {"box": "blue_5", "place": [0.3737, 0.4383]}]', cost: 16.804256,
  lower_bound: 12.241825, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0032}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.993, 0.163]
  red_2:
    color: red
    position: [0.603, 0.177]
  red_3:
    color: red
    position: [0.323, 0.149]
  red_4:
    color: red
    position: [1.109, 0.114]
  red_5:
    color: red
    position: [0.022, 0.029]
  blue_1:
    color: blue
    position: [0.214, 0.45]
  blue_2:
    color: blue
    position: [0.26, 0.388]
  blue_3:
    color: blue
    position: [0.726, 0.56]
  blue_4:
    color: blue
    position: [0.324, 0.086]
  blue_5:
    color: blue
    position: [0.924, 0.221]
  blue_6:
    color: blue
    position: [0.499, 0.242]
  green_1:
    color: green
    position: [1.044, 0.175]
  green_2:
    color: green
    position: [0.97, 0.272]
  green_3:
    color: green
    position: [0.66, 0.465]
  green_4:
    color: green
    position: [0.709, 0.76]
bowls:
  bowl_1:
    center: [0.848, 0.477]
    radius: 0.06
  bowl_2:
    center: [1.106, 0.308]
    radius: 0.056
  bowl_3:
    center: [0.906, 0.151]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.781, 0.181]
  radius: 0.107
- type: polygon
  color: blue
  vertices:
  - [0.407, 0.41]
  - [0.247, 0.546]
  - [0.111, 0.386]
  - [0.271, 0.25]
- type: line
  color: green
  start: [0.183, 0.694]
  end: [0.585, 0.624]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
