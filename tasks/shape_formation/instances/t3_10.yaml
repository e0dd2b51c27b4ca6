task: shape_formation
id: t3_10
tier: 3
seed: 7300011
reference: {answer: '[{"box": "red_5", "place": [0.434, 0.5543]}, {"box": "blue_5", "place": [0.8204,
    0.3157]}, {"box": "blue_4", "place": [0.942, 0.3029]}, {"box": "blue_1", "place": [0.9917, 0.4146]},
    {"box": "red_3", "place": [0.496, 0.6444]}, {"box": "blue_2", "place": [0.9009, 0.4964]}, {"box":
    "red_2", "place": [0.4294, 0.7312]}, {"box": "red_1", "place": [0.3292, 0.5854]}, {"box": "red_4",
    "place": [0.3264, 0.6947]}, {"box": "blue_3", "place": [0.795, 0.4353]}]', cost: 11.94643, lower_bound: 9.359391,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.015}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.327, 0.137]
  red_2:
    color: red
    position: [0.839, 0.616]
  red_3:
    color: red
    position: [1.038, 0.485]
  red_4:
    color: red
    position: [0.215, 0.166]
  red_5:
    color: red
    position: [0.404, 0.117]
  blue_1:
    color: blue
    position: [1.165, 0.652]
  blue_2:
    color: blue
    position: [0.892, 0.663]
  blue_3:
    color: blue
    position: [0.196, 0.696]
  blue_4:
    color: blue
    position: [1.064, 0.13]
  blue_5:
    color: blue
    position: [0.575, 0.394]
bowls:
  bowl_1:
    center: [0.564, 0.533]
    radius: 0.062
  bowl_2:
    center: [0.477, 0.273]
    radius: 0.062
  bowl_3:
    center: [0.165, 0.293]
    radius: 0.07
shapes:
- type: circle
  color: red
  center: [0.403, 0.642]
  radius: 0.093
- type: circle
  color: blue
  center: [0.89, 0.393]
  radius: 0.104
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
