task: shape_formation
id: t5_19
tier: 5
seed: 7500020
reference: {answer: '[{"box": "green_2", "place": [0.6436666666666666, 0.21766666666666667]}, {"box":
    "green_1", "place": [0.5443333333333333, 0.29833333333333334]}, {"box": "green_4", "place": [0.743,
    0.137]}, {"box": "blue_2", "place": [0.22740000000000005, 0.2368]}, {"box": "blue_1", "place": [0.1318,
    0.25026666666666664]}, {"box": "red_1", "place": [0.7363456669121424, 0.3918785515987944]}, {"box":
    "blue_3", "place": [0.3302, 0.30106666666666665]}, {"box": "blue_4", "place": [0.0738, 0.37093333333333334]},
    {"box": "red_3", "place": [0.78459536700801, 0.5797987262996837]}, {"box": "blue_5", "place": [0.17659999999999998,
    0.4352]}, {"box": "green_3", "place": [0.445, 0.379]}, {"box": "red_5", "place": [0.6922045175648797,
    0.5033663684908152]}, {"box": "red_4", "place": [0.8560172469543664, 0.3994076492368695]}, {"box":
    "red_2", "place": [0.8858372015606016, 0.5155487043738372]}, {"box": "blue_6", "place": [0.2722, 0.4217333333333333]}]',
  cost: 16.539852, lower_bound: 15.958306, bound_method: 'the larger of the least f-value left open by
    A* after 200000 expansions and: each box moved once (2 handling + distance to its outline / v_max),
    home to the nearest box, the least start-to-outline distance per later empty leg', proven: false,
  solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan, seconds: 0.1887}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.223, 0.189]
  red_2:
    color: red
    position: [1.076, 0.353]
  red_3:
    color: red
    position: [0.132, 0.494]
  red_4:
    color: red
    position: [0.66, 0.423]
  red_5:
    color: red
    position: [0.369, 0.492]
  blue_1:
    color: blue
    position: [0.039, 0.086]
  blue_2:
    color: blue
    position: [1.051, 0.058]
  blue_3:
    color: blue
    position: [0.872, 0.382]
  blue_4:
    color: blue
    position: [0.229, 0.513]
  blue_5:
    color: blue
    position: [0.778, 0.675]
  blue_6:
    color: blue
    position: [1.069, 0.554]
  green_1:
    color: green
    position: [0.635, 0.295]
  green_2:
    color: green
    position: [0.86, 0.206]
  green_3:
    color: green
    position: [0.056, 0.613]
  green_4:
    color: green
    position: [0.89, 0.157]
bowls:
  bowl_1:
    center: [0.697, 0.584]
    radius: 0.043
  bowl_2:
    center: [0.13, 0.161]
    radius: 0.062
  bowl_3:
    center: [0.554, 0.132]
    radius: 0.045
shapes:
- type: circle
  color: red
  center: [0.791, 0.478]
  radius: 0.102
- type: polygon
  color: blue
  vertices:
  - [0.336, 0.289]
  - [0.249, 0.47]
  - [0.068, 0.383]
  - [0.155, 0.202]
- type: line
  color: green
  start: [0.743, 0.137]
  end: [0.445, 0.379]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 19.9
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.843, 1.157]
