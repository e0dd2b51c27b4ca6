task: shape_formation
id: t6_02
tier: 6
seed: 7600003
reference: {answer: '[{"box": "blue_2", "place": [0.7693708685478278, 0.5404898778668603]}, {"box": "blue_6",
    "place": [0.8702055011973685, 0.6913009010581896]}, {"box": "green_3", "place": [0.5728000000000001,
    0.2838666666666666]}, {"box": "green_6", "place": [0.48146666666666676, 0.26080000000000003]}, {"box":
    "red_3", "place": [1.0913652677960295, 0.062452445440247514]}, {"box": "blue_1", "place": [0.8337323962151794,
    0.5103467519921365]}, {"box": "red_1", "place": [1.110913901908336, 0.2171958183022136]}, {"box":
    "green_5", "place": [0.6268, 0.18319999999999995]}, {"box": "green_2", "place": [0.5725333333333332,
    0.11519999999999997]}, {"box": "green_1", "place": [0.48119999999999996, 0.09213333333333337]}, {"box":
    "green_4", "place": [0.42719999999999997, 0.1928]}, {"box": "red_4", "place": [1.0041428522364033,
    0.10349619872365932]}, {"box": "blue_5", "place": [0.8756545160886033, 0.6201427802320563]}, {"box":
    "blue_4", "place": [0.7542238385219303, 0.6723039045854886]}, {"box": "blue_3", "place": [0.6952213951564482,
    0.6316736897400435]}, {"box": "red_5", "place": [1.0162245725514443, 0.1991328626861525]}, {"box":
    "red_2", "place": [1.1573534055077872, 0.13272267484772707]}]', cost: 18.915426, lower_bound: 17.308474,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 1.2626}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.006, 0.659]
  red_2:
    color: red
    position: [1.112, 0.624]
  red_3:
    color: red
    position: [0.282, 0.214]
  red_4:
    color: red
    position: [0.177, 0.255]
  red_5:
    color: red
    position: [0.678, 0.554]
  blue_1:
    color: blue
    position: [0.943, 0.351]
  blue_2:
    color: blue
    position: [0.543, 0.232]
  blue_3:
    color: blue
    position: [0.201, 0.481]
  blue_4:
    color: blue
    position: [0.624, 0.771]
  blue_5:
    color: blue
    position: [1.058, 0.162]
  blue_6:
    color: blue
    position: [0.777, 0.612]
  green_1:
    color: green
    position: [0.346, 0.055]
  green_2:
    color: green
    position: [0.486, 0.2]
  green_3:
    color: green
    position: [0.728, 0.757]
  green_4:
    color: green
    position: [0.28, 0.114]
  green_5:
    color: green
    position: [1.027, 0.466]
  green_6:
    color: green
    position: [0.476, 0.364]
bowls:
  bowl_1:
    center: [1.115, 0.344]
    radius: 0.061
  bowl_2:
    center: [0.303, 0.702]
    radius: 0.05
  bowl_3:
    center: [0.701, 0.275]
    radius: 0.06
  bowl_4:
    center: [0.34, 0.441]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [1.076, 0.143]
  radius: 0.082
- type: polygon
  color: blue
  vertices:
  - [0.905, 0.697]
  - [0.673, 0.659]
  - [0.821, 0.477]
- type: polygon
  color: green
  vertices:
  - [0.411, 0.223]
  - [0.492, 0.072]
  - [0.643, 0.153]
  - [0.562, 0.304]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 22.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.805, 1.195]
