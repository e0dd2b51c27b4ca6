task: shape_formation
id: t6_14
tier: 6
seed: 7600015
reference: {answer: '[{"box": "red_5", "place": [0.6618372015606016, 0.4614512956261629]}, {"box": "blue_4",
    "place": [0.2724016946716605, 0.22856303955694302]}, {"box": "red_3", "place": [0.56059536700801,
    0.3972012737003163]}, {"box": "green_3", "place": [1.1042, 0.597]}, {"box": "blue_1", "place": [0.18935468842830327,
    0.24645812147382185]}, {"box": "green_1", "place": [0.9358000000000001, 0.515]}, {"box": "blue_6",
    "place": [0.29040734357719533, 0.367106504746753]}, {"box": "green_5", "place": [0.9451333333333333,
    0.6216666666666667]}, {"box": "red_1", "place": [0.6320172469543662, 0.5775923507631305]}, {"box":
    "green_4", "place": [1.0076666666666667, 0.47646666666666665]}, {"box": "green_2", "place": [1.0948666666666667,
    0.4903333333333333]}, {"box": "red_4", "place": [0.5123456669121422, 0.5851214484012055]}, {"box":
    "blue_3", "place": [0.2642039037334909, 0.4479101461220292]}, {"box": "blue_2", "place": [0.13515349575513716,
    0.39438924048759566]}, {"box": "red_2", "place": [0.4682045175648796, 0.4736336315091848]}, {"box":
    "blue_5", "place": [0.07843281475445055, 0.33139829500785317]}, {"box": "green_6", "place": [1.0323333333333333,
    0.6355333333333334]}]', cost: 20.610082, lower_bound: 18.804667, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 2.0047}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.719, 0.745]
  red_2:
    color: red
    position: [0.034, 0.11]
  red_3:
    color: red
    position: [0.216, 0.19]
  red_4:
    color: red
    position: [0.555, 0.776]
  red_5:
    color: red
    position: [0.796, 0.047]
  blue_1:
    color: blue
    position: [1.077, 0.67]
  blue_2:
    color: blue
    position: [0.103, 0.533]
  blue_3:
    color: blue
    position: [0.315, 0.635]
  blue_4:
    color: blue
    position: [0.691, 0.421]
  blue_5:
    color: blue
    position: [0.039, 0.614]
  blue_6:
    color: blue
    position: [0.888, 0.74]
  green_1:
    color: green
    position: [0.119, 0.239]
  green_2:
    color: green
    position: [1.169, 0.279]
  green_3:
    color: green
    position: [0.506, 0.387]
  green_4:
    color: green
    position: [0.424, 0.324]
  green_5:
    color: green
    position: [0.246, 0.367]
  green_6:
    color: green
    position: [0.055, 0.281]
bowls:
  bowl_1:
    center: [0.842, 0.649]
    radius: 0.062
  bowl_2:
    center: [0.331, 0.169]
    radius: 0.054
  bowl_3:
    center: [0.908, 0.055]
    radius: 0.051
  bowl_4:
    center: [0.811, 0.414]
    radius: 0.062
shapes:
- type: circle
  color: red
  center: [0.567, 0.499]
  radius: 0.102
- type: polygon
  color: blue
  vertices:
  - [0.267, 0.187]
  - [0.303, 0.464]
  - [0.045, 0.357]
- type: polygon
  color: green
  vertices:
  - [1.107, 0.629]
  - [0.947, 0.643]
  - [0.933, 0.483]
  - [1.093, 0.469]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 24.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.813, 1.187]
