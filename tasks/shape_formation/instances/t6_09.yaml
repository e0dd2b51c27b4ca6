task: shape_formation
id: t6_09
tier: 6
seed: 7600010
reference: {answer: '[{"box": "green_3", "place": [0.9586, 0.0749]}, {"box": "blue_2", "place": [0.905,
    0.442]}, {"box": "blue_6", "place": [1.0506, 0.5408]}, {"box": "green_4", "place": [1.0434, 0.2331]},
    {"box": "red_2", "place": [0.3358, 0.5406]}, {"box": "green_5", "place": [0.8789, 0.2354]}, {"box":
    "green_2", "place": [1.0371, 0.1506]}, {"box": "blue_3", "place": [1.1078, 0.457]}, {"box": "blue_1",
    "place": [1.0064, 0.4495]}, {"box": "red_4", "place": [0.4257, 0.6216]}, {"box": "red_3", "place":
    [0.3765, 0.7322]}, {"box": "blue_4", "place": [0.9491, 0.5337]}, {"box": "blue_5", "place": [0.9932,
    0.6247]}, {"box": "red_1", "place": [0.2561, 0.7195]}, {"box": "green_1", "place": [0.9574, 0.3111]},
    {"box": "red_5", "place": [0.2309, 0.6011]}, {"box": "green_6", "place": [0.8726, 0.1529]}]', cost: 20.658177,
  lower_bound: 15.097341, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0426}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.998, 0.548]
  red_2:
    color: red
    position: [0.823, 0.32]
  red_3:
    color: red
    position: [0.527, 0.717]
  red_4:
    color: red
    position: [0.671, 0.505]
  red_5:
    color: red
    position: [0.349, 0.198]
  blue_1:
    color: blue
    position: [0.949, 0.404]
  blue_2:
    color: blue
    position: [0.605, 0.15]
  blue_3:
    color: blue
    position: [1.091, 0.309]
  blue_4:
    color: blue
    position: [0.272, 0.589]
  blue_5:
    color: blue
    position: [0.581, 0.769]
  blue_6:
    color: blue
    position: [0.778, 0.57]
  green_1:
    color: green
    position: [0.109, 0.751]
  green_2:
    color: green
    position: [0.832, 0.191]
  green_3:
    color: green
    position: [0.315, 0.073]
  green_4:
    color: green
    position: [1.153, 0.626]
  green_5:
    color: green
    position: [0.157, 0.627]
  green_6:
    color: green
    position: [0.022, 0.337]
bowls:
  bowl_1:
    center: [0.686, 0.618]
    radius: 0.06
  bowl_2:
    center: [0.767, 0.085]
    radius: 0.059
  bowl_3:
    center: [0.51, 0.254]
    radius: 0.044
  bowl_4:
    center: [0.477, 0.456]
    radius: 0.068
shapes:
- type: circle
  color: red
  center: [0.325, 0.643]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.905, 0.442]
  - [1.108, 0.457]
  - [0.993, 0.625]
- type: polygon
  color: green
  vertices:
  - [1.081, 0.199]
  - [0.952, 0.316]
  - [0.835, 0.187]
  - [0.964, 0.07]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
