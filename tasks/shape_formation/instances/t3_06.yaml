task: shape_formation
id: t3_06
tier: 3
seed: 7300007
reference: {answer: '[{"box": "red_5", "place": [0.5321, 0.3596]}, {"box": "blue_2", "place": [0.7986,
    0.1871]}, {"box": "red_2", "place": [0.638, 0.4207]}, {"box": "blue_3", "place": [0.8688, 0.37]},
    {"box": "blue_5", "place": [0.9002, 0.2531]}, {"box": "red_1", "place": [0.4413, 0.4414]}, {"box":
    "blue_4", "place": [0.7479, 0.3764]}, {"box": "red_3", "place": [0.6126, 0.5403]}, {"box": "red_4",
    "place": [0.491, 0.5531]}, {"box": "blue_1", "place": [0.7045, 0.2633]}]', cost: 13.752762, lower_bound: 10.029042,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0111}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.072, 0.205]
  red_2:
    color: red
    position: [0.827, 0.374]
  red_3:
    color: red
    position: [1.036, 0.601]
  red_4:
    color: red
    position: [0.891, 0.764]
  red_5:
    color: red
    position: [1.098, 0.084]
  blue_1:
    color: blue
    position: [0.082, 0.493]
  blue_2:
    color: blue
    position: [0.126, 0.444]
  blue_3:
    color: blue
    position: [0.6, 0.774]
  blue_4:
    color: blue
    position: [0.158, 0.61]
  blue_5:
    color: blue
    position: [1.146, 0.585]
bowls:
  bowl_1:
    center: [0.813, 0.709]
    radius: 0.06
  bowl_2:
    center: [0.366, 0.145]
    radius: 0.049
  bowl_3:
    center: [1.025, 0.392]
    radius: 0.051
shapes:
- type: circle
  color: red
  center: [0.543, 0.463]
  radius: 0.104
- type: circle
  color: blue
  center: [0.804, 0.29]
  radius: 0.103
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
