task: shape_formation
id: t6_19
tier: 6
seed: 7600020
reference: {answer: '[{"box": "red_3", "place": [0.8688643183127153, 0.407594147434418]}, {"box": "green_2",
    "place": [0.6312, 0.2932]}, {"box": "blue_6", "place": [0.22301476012473315, 0.3562704908901919]},
    {"box": "green_6", "place": [0.5288, 0.46479999999999994]}, {"box": "green_4", "place": [0.6154666666666666,
    0.4572]}, {"box": "blue_5", "place": [0.1446256083305939, 0.19396717847929906]}, {"box": "green_3",
    "place": [0.4748, 0.3641333333333333]}, {"box": "red_4", "place": [0.7731323987960522, 0.4526421693308456]},
    {"box": "red_1", "place": [0.941290323118303, 0.4847200089792126]}, {"box": "blue_4", "place": [0.10761879079801542,
    0.37375472866696735]}, {"box": "blue_3", "place": [0.2821316889399317, 0.3169249482113439]}, {"box":
    "green_1", "place": [0.5445333333333333, 0.3008]}, {"box": "blue_1", "place": [0.208796569558777,
    0.2261290861203906]}, {"box": "red_5", "place": [0.786392823532073, 0.557609239533582]}, {"box": "red_2",
    "place": [0.8903201362408565, 0.5774344347219418]}, {"box": "green_5", "place": [0.6851999999999999,
    0.39386666666666664]}, {"box": "blue_2", "place": [0.1024928975478916, 0.30281001466794666]}]', cost: 19.624075,
  lower_bound: 18.056826, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 2.4695}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.135, 0.099]
  red_2:
    color: red
    position: [1.088, 0.73]
  red_3:
    color: red
    position: [0.818, 0.029]
  red_4:
    color: red
    position: [0.495, 0.24]
  red_5:
    color: red
    position: [0.291, 0.238]
  blue_1:
    color: blue
    position: [1.08, 0.11]
  blue_2:
    color: blue
    position: [0.831, 0.225]
  blue_3:
    color: blue
    position: [0.3, 0.319]
  blue_4:
    color: blue
    position: [1.097, 0.616]
  blue_5:
    color: blue
    position: [0.815, 0.108]
  blue_6:
    color: blue
    position: [0.607, 0.344]
  green_1:
    color: green
    position: [0.541, 0.324]
  green_2:
    color: green
    position: [0.88, 0.211]
  green_3:
    color: green
    position: [0.283, 0.071]
  green_4:
    color: green
    position: [0.67, 0.432]
  green_5:
    color: green
    position: [1.06, 0.524]
  green_6:
    color: green
    position: [0.351, 0.543]
bowls:
  bowl_1:
    center: [0.566, 0.563]
    radius: 0.056
  bowl_2:
    center: [0.143, 0.071]
    radius: 0.068
  bowl_3:
    center: [0.983, 0.256]
    radius: 0.067
  bowl_4:
    center: [0.267, 0.6]
    radius: 0.046
shapes:
- type: circle
  color: red
  center: [0.852, 0.496]
  radius: 0.09
- type: polygon
  color: blue
  vertices:
  - [0.073, 0.379]
  - [0.157, 0.162]
  - [0.304, 0.344]
- type: polygon
  color: green
  vertices:
  - [0.615, 0.263]
  - [0.696, 0.414]
  - [0.545, 0.495]
  - [0.464, 0.344]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 23.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.823, 1.177]
