task: shape_formation
id: t3_18
tier: 3
seed: 7300019
reference: {answer: '[{"box": "red_2", "place": [0.9122, 0.3769]}, {"box": "red_1", "place": [1.0265,
    0.3919]}, {"box": "blue_1", "place": [0.4692, 0.36]}, {"box": "red_5", "place": [0.8626, 0.4809]},
    {"box": "red_3", "place": [0.9462, 0.5602]}, {"box": "blue_5", "place": [0.4176, 0.455]}, {"box":
    "blue_2", "place": [0.3113, 0.4353]}, {"box": "blue_3", "place": [0.2971, 0.3281]}, {"box": "blue_4",
    "place": [0.3948, 0.2815]}, {"box": "red_4", "place": [1.0475, 0.5052]}]', cost: 13.10331, lower_bound: 8.449892,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.018}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.51, 0.078]
  red_2:
    color: red
    position: [0.281, 0.053]
  red_3:
    color: red
    position: [0.459, 0.558]
  red_4:
    color: red
    position: [0.331, 0.205]
  red_5:
    color: red
    position: [0.021, 0.178]
  blue_1:
    color: blue
    position: [0.629, 0.154]
  blue_2:
    color: blue
    position: [0.086, 0.378]
  blue_3:
    color: blue
    position: [0.119, 0.308]
  blue_4:
    color: blue
    position: [0.123, 0.154]
  blue_5:
    color: blue
    position: [0.409, 0.449]
bowls:
  bowl_1:
    center: [0.4, 0.374]
    radius: 0.045
  bowl_2:
    center: [0.79, 0.162]
    radius: 0.062
  bowl_3:
    center: [0.792, 0.646]
    radius: 0.055
shapes:
- type: circle
  color: red
  center: [0.959, 0.463]
  radius: 0.098
- type: circle
  color: blue
  center: [0.378, 0.372]
  radius: 0.092
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
