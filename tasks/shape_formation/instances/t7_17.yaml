task: shape_formation
id: t7_17
tier: 7
seed: 7700018
reference: {answer: '[{"box": "green_1", "place": [0.3907333333333334, 0.4341333333333333]}, {"box": "yellow_4",
    "place": [1.0696666666666665, 0.6516666666666666]}, {"box": "red_4", "place": [0.9243455202091017,
    0.13640265838583726]}, {"box": "red_1", "place": [0.8773396811999009, 0.05089935464532035]}, {"box":
    "green_2", "place": [0.5100666666666667, 0.4494666666666667]}, {"box": "green_4", "place": [0.45126666666666665,
    0.6238666666666667]}, {"box": "red_3", "place": [0.7692665455563593, 0.1659855549504424]}, {"box":
    "yellow_1", "place": [1.0143333333333333, 0.5623333333333334]}, {"box": "blue_3", "place": [0.4986375475975365,
    0.10528271466476129]}, {"box": "blue_1", "place": [0.42965277806819396, 0.21425865493575164]}, {"box":
    "yellow_3", "place": [1.125, 0.741]}, {"box": "green_3", "place": [0.5082, 0.5584]}, {"box": "blue_2",
    "place": [0.36510474919670927, 0.21219902347374756]}, {"box": "green_6", "place": [0.33380000000000004,
    0.4996]}, {"box": "green_5", "place": [0.3319333333333334, 0.6085333333333334]}, {"box": "red_5",
    "place": [0.7814956039240227, 0.06918259020791892]}, {"box": "blue_5", "place": [0.4683179434589539,
    0.04849294354492069]}, {"box": "blue_4", "place": [0.339439314486318, 0.0434976478483069]}, {"box":
    "blue_6", "place": [0.30503491639890307, 0.09806634115791582]}, {"box": "yellow_2", "place": [0.959,
    0.473]}, {"box": "red_2", "place": [0.8575526491106151, 0.20752984181048117]}]', cost: 22.974068,
  lower_bound: 21.090516, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 1.6459}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.842, 0.068]
  red_2:
    color: red
    position: [0.918, 0.59]
  red_3:
    color: red
    position: [0.41, 0.615]
  red_4:
    color: red
    position: [1.064, 0.587]
  red_5:
    color: red
    position: [0.038, 0.572]
  blue_1:
    color: blue
    position: [0.46, 0.215]
  blue_2:
    color: blue
    position: [0.598, 0.508]
  blue_3:
    color: blue
    position: [1.084, 0.512]
  blue_4:
    color: blue
    position: [0.387, 0.129]
  blue_5:
    color: blue
    position: [0.613, 0.047]
  blue_6:
    color: blue
    position: [0.062, 0.156]
  green_1:
    color: green
    position: [0.594, 0.277]
  green_2:
    color: green
    position: [0.895, 0.093]
  green_3:
    color: green
    position: [0.655, 0.574]
  green_4:
    color: green
    position: [0.352, 0.602]
  green_5:
    color: green
    position: [0.155, 0.609]
  green_6:
    color: green
    position: [0.067, 0.518]
  yellow_1:
    color: yellow
    position: [0.929, 0.526]
  yellow_2:
    color: yellow
    position: [0.107, 0.155]
  yellow_3:
    color: yellow
    position: [0.124, 0.467]
  yellow_4:
    color: yellow
    position: [0.429, 0.367]
bowls:
  bowl_1:
    center: [0.391, 0.297]
    radius: 0.048
  bowl_2:
    center: [1.008, 0.142]
    radius: 0.058
  bowl_3:
    center: [0.237, 0.554]
    radius: 0.055
  bowl_4:
    center: [1.139, 0.276]
    radius: 0.058
shapes:
- type: circle
  color: red
  center: [0.842, 0.126]
  radius: 0.083
- type: polygon
  color: blue
  vertices:
  - [0.275, 0.041]
  - [0.533, 0.051]
  - [0.395, 0.269]
- type: polygon
  color: green
  vertices:
  - [0.32, 0.607]
  - [0.343, 0.428]
  - [0.522, 0.451]
  - [0.499, 0.63]
- type: line
  color: yellow
  start: [1.125, 0.741]
  end: [0.959, 0.473]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 27.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.808, 1.192]
