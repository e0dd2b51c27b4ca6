task: shape_formation
id: t3_12
tier: 3
seed: 7300013
reference: {answer: '[{"box": "red_3", "place": [0.329, 0.5824]}, {"box": "blue_2", "place": [0.6243,
    0.223]}, {"box": "red_1", "place": [0.2854, 0.6737]}, {"box": "blue_5", "place": [0.58, 0.136]}, {"box":
    "blue_4", "place": [0.649, 0.067]}, {"box": "blue_3", "place": [0.736, 0.1113]}, {"box": "red_5",
    "place": [0.4292, 0.5956]}, {"box": "blue_1", "place": [0.7207, 0.2077]}, {"box": "red_4", "place":
    [0.4476, 0.695]}, {"box": "red_2", "place": [0.3588, 0.7433]}]', cost: 12.190418, lower_bound: 9.231737,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0026}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.571, 0.178]
  red_2:
    color: red
    position: [1.111, 0.597]
  red_3:
    color: red
    position: [0.532, 0.066]
  red_4:
    color: red
    position: [0.986, 0.305]
  red_5:
    color: red
    position: [0.867, 0.075]
  blue_1:
    color: blue
    position: [0.825, 0.275]
  blue_2:
    color: blue
    position: [0.388, 0.571]
  blue_3:
    color: blue
    position: [0.681, 0.141]
  blue_4:
    color: blue
    position: [0.398, 0.158]
  blue_5:
    color: blue
    position: [0.065, 0.272]
bowls:
  bowl_1:
    center: [0.771, 0.715]
    radius: 0.061
  bowl_2:
    center: [0.975, 0.149]
    radius: 0.05
  bowl_3:
    center: [0.1, 0.692]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.37, 0.658]
  radius: 0.086
- type: circle
  color: blue
  center: [0.662, 0.149]
  radius: 0.083
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
