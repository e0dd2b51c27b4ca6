task: shape_formation
id: t7_04
tier: 7
seed: 7700006
reference: {answer: '[{"box": "green_1", "place": [0.9381, 0.1903]}, {"box": "blue_1", "place": [0.6787,
    0.3783]}, {"box": "green_3", "place": [0.8919, 0.3757]}, {"box": "blue_5", "place": [0.7109, 0.4988]},
    {"box": "green_4", "place": [0.9827, 0.3638]}, {"box": "red_5", "place": [0.6279, 0.2632]}, {"box":
    "red_4", "place": [0.5645, 0.1656]}, {"box": "red_2", "place": [0.4521, 0.1957]}, {"box": "red_1",
    "place": [0.5546, 0.3536]}, {"box": "blue_2", "place": [0.501, 0.555]}, {"box": "green_6", "place":
    [0.7973, 0.3176]}, {"box": "blue_3", "place": [0.743, 0.6199]}, {"box": "green_5", "place": [1.0327,
    0.2484]}, {"box": "yellow_3", "place": [0.325, 0.107]}, {"box": "blue_6", "place": [0.5899, 0.4666]},
    {"box": "yellow_1", "place": [0.2517, 0.2123]}, {"box": "yellow_4", "place": [0.105, 0.423]}, {"box":
    "yellow_2", "place": [0.1783, 0.3177]}, {"box": "red_3", "place": [0.446, 0.3119]}, {"box": "green_2",
    "place": [0.8472, 0.2023]}, {"box": "blue_4", "place": [0.622, 0.5875]}]', cost: 20.666206, lower_bound: 15.237558,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0656}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.514, 0.35]
  red_2:
    color: red
    position: [0.551, 0.062]
  red_3:
    color: red
    position: [0.193, 0.628]
  red_4:
    color: red
    position: [0.608, 0.166]
  red_5:
    color: red
    position: [1.084, 0.413]
  blue_1:
    color: blue
    position: [0.968, 0.063]
  blue_2:
    color: blue
    position: [0.352, 0.438]
  blue_3:
    color: blue
    position: [0.98, 0.548]
  blue_4:
    color: blue
    position: [1.027, 0.508]
  blue_5:
    color: blue
    position: [0.85, 0.381]
  blue_6:
    color: blue
    position: [0.255, 0.377]
  green_1:
    color: green
    position: [0.708, 0.105]
  green_2:
    color: green
    position: [0.485, 0.046]
  green_3:
    color: green
    position: [0.791, 0.485]
  green_4:
    color: green
    position: [0.714, 0.555]
  green_5:
    color: green
    position: [1.033, 0.562]
  green_6:
    color: green
    position: [0.571, 0.66]
  yellow_1:
    color: yellow
    position: [0.326, 0.513]
  yellow_2:
    color: yellow
    position: [0.058, 0.416]
  yellow_3:
    color: yellow
    position: [1.11, 0.324]
  yellow_4:
    color: yellow
    position: [0.02, 0.519]
bowls:
  bowl_1:
    center: [0.365, 0.717]
    radius: 0.061
  bowl_2:
    center: [0.89, 0.589]
    radius: 0.063
  bowl_3:
    center: [0.298, 0.301]
    radius: 0.045
  bowl_4:
    center: [0.091, 0.318]
    radius: 0.056
shapes:
- type: circle
  color: red
  center: [0.529, 0.258]
  radius: 0.099
- type: polygon
  color: blue
  vertices:
  - [0.501, 0.555]
  - [0.679, 0.378]
  - [0.743, 0.62]
- type: polygon
  color: green
  vertices:
  - [0.866, 0.159]
  - [1.039, 0.234]
  - [0.964, 0.407]
  - [0.791, 0.332]
- type: line
  color: yellow
  start: [0.325, 0.107]
  end: [0.105, 0.423]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
