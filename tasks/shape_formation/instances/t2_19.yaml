task: shape_formation
id: t2_19
tier: 2
seed: 7200020
reference: {answer: '[{"box": "blue_3", "place": [0.2314, 0.284]}, {"box": "red_3", "place": [0.9261,
    0.2141]}, {"box": "blue_4", "place": [0.3246, 0.154]}, {"box": "red_4", "place": [1.0439, 0.1741]},
    {"box": "blue_1", "place": [0.343, 0.2656]}, {"box": "red_2", "place": [0.9661, 0.3319]}, {"box":
    "red_1", "place": [1.0839, 0.2919]}, {"box": "blue_2", "place": [0.213, 0.1724]}]', cost: 10.981935,
  lower_bound: 8.451239, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0066}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.112, 0.607]
  red_2:
    color: red
    position: [0.701, 0.441]
  red_3:
    color: red
    position: [0.163, 0.406]
  red_4:
    color: red
    position: [0.391, 0.18]
  blue_1:
    color: blue
    position: [0.761, 0.451]
  blue_2:
    color: blue
    position: [1.057, 0.523]
  blue_3:
    color: blue
    position: [0.827, 0.628]
  blue_4:
    color: blue
    position: [0.729, 0.322]
bowls:
  bowl_1:
    center: [0.816, 0.356]
    radius: 0.046
  bowl_2:
    center: [0.658, 0.11]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [1.005, 0.253]
  radius: 0.088
- type: circle
  color: blue
  center: [0.278, 0.219]
  radius: 0.08
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
