task: shape_formation
id: t1_06
tier: 1
seed: 7100007
reference: {answer: '[{"box": "red_3", "place": [0.483, 0.352]}, {"box": "blue_1", "place": [0.357, 0.6777]},
    {"box": "blue_2", "place": [0.2847, 0.75]}, {"box": "red_2", "place": [0.4354, 0.4345]}, {"box": "blue_3",
    "place": [0.2583, 0.6513]}, {"box": "red_1", "place": [0.5306, 0.4345]}]', cost: 6.37719, lower_bound: 5.057372,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0223}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.031, 0.778]
  red_2:
    color: red
    position: [0.094, 0.609]
  red_3:
    color: red
    position: [0.13, 0.23]
  blue_1:
    color: blue
    position: [0.453, 0.24]
  blue_2:
    color: blue
    position: [0.325, 0.764]
  blue_3:
    color: blue
    position: [0.308, 0.518]
bowls:
  bowl_1:
    center: [1.102, 0.381]
    radius: 0.062
shapes:
- type: circle
  color: red
  center: [0.483, 0.407]
  radius: 0.055
- type: circle
  color: blue
  center: [0.3, 0.693]
  radius: 0.059
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
