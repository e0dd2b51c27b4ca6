task: shape_formation
id: t2_10
tier: 2
seed: 7200011
reference: {answer: '[{"box": "red_3", "place": [0.5814, 0.6912]}, {"box": "blue_2", "place": [0.7308,
    0.2528]}, {"box": "red_1", "place": [0.6388, 0.6054]}, {"box": "blue_3", "place": [0.8168, 0.2852]},
    {"box": "blue_1", "place": [0.8492, 0.1992]}, {"box": "red_4", "place": [0.7246, 0.6628]}, {"box":
    "red_2", "place": [0.6672, 0.7486]}, {"box": "blue_4", "place": [0.7632, 0.1668]}]', cost: 9.526027,
  lower_bound: 7.186261, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0309}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.72, 0.511]
  red_2:
    color: red
    position: [1.055, 0.713]
  red_3:
    color: red
    position: [0.643, 0.512]
  red_4:
    color: red
    position: [0.899, 0.34]
  blue_1:
    color: blue
    position: [1.152, 0.28]
  blue_2:
    color: blue
    position: [0.353, 0.736]
  blue_3:
    color: blue
    position: [0.605, 0.733]
  blue_4:
    color: blue
    position: [0.266, 0.563]
bowls:
  bowl_1:
    center: [0.605, 0.35]
    radius: 0.064
  bowl_2:
    center: [0.11, 0.344]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.653, 0.677]
  radius: 0.073
- type: circle
  color: blue
  center: [0.79, 0.226]
  radius: 0.065
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
