task: shape_formation
id: t1_08
tier: 1
seed: 7100009
reference: {answer: '[{"box": "blue_2", "place": [0.5205, 0.1035]}, {"box": "red_2", "place": [0.3465,
    0.3911]}, {"box": "blue_1", "place": [0.4998, 0.1966]}, {"box": "red_1", "place": [0.4313, 0.356]},
    {"box": "red_3", "place": [0.4193, 0.447]}, {"box": "blue_3", "place": [0.5907, 0.1679]}]', cost: 6.319701,
  lower_bound: 4.980766, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0266}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.477, 0.156]
  red_2:
    color: red
    position: [0.294, 0.065]
  red_3:
    color: red
    position: [0.878, 0.753]
  blue_1:
    color: blue
    position: [0.153, 0.341]
  blue_2:
    color: blue
    position: [0.39, 0.036]
  blue_3:
    color: blue
    position: [0.465, 0.499]
bowls:
  bowl_1:
    center: [1.085, 0.444]
    radius: 0.051
shapes:
- type: circle
  color: red
  center: [0.399, 0.398]
  radius: 0.053
- type: circle
  color: blue
  center: [0.537, 0.156]
  radius: 0.055
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
