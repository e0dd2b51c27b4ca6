task: shape_formation
id: t2_18
tier: 2
seed: 7200019
reference: {answer: '[{"box": "blue_4", "place": [0.3453, 0.2407]}, {"box": "blue_2", "place": [0.2887,
    0.3467]}, {"box": "blue_1", "place": [0.3947, 0.4033]}, {"box": "red_2", "place": [0.684, 0.3301]},
    {"box": "red_1", "place": [0.6591, 0.423]}, {"box": "red_4", "place": [0.752, 0.4479]}, {"box": "red_3",
    "place": [0.7769, 0.355]}, {"box": "blue_3", "place": [0.4513, 0.2973]}]', cost: 8.570092, lower_bound: 7.013234,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0108}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.59, 0.468]
  red_2:
    color: red
    position: [0.321, 0.506]
  red_3:
    color: red
    position: [0.964, 0.318]
  red_4:
    color: red
    position: [0.683, 0.776]
  blue_1:
    color: blue
    position: [0.299, 0.608]
  blue_2:
    color: blue
    position: [0.082, 0.517]
  blue_3:
    color: blue
    position: [1.086, 0.204]
  blue_4:
    color: blue
    position: [0.243, 0.109]
bowls:
  bowl_1:
    center: [0.952, 0.107]
    radius: 0.063
  bowl_2:
    center: [0.116, 0.616]
    radius: 0.067
shapes:
- type: circle
  color: red
  center: [0.718, 0.389]
  radius: 0.068
- type: circle
  color: blue
  center: [0.37, 0.322]
  radius: 0.085
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
