task: shape_formation
id: t1_14
tier: 1
seed: 7100015
reference: {answer: '[{"box": "red_1", "place": [0.4204, 0.3922]}, {"box": "blue_3", "place": [0.3307,
    0.6108]}, {"box": "blue_2", "place": [0.3352, 0.7146]}, {"box": "red_3", "place": [0.4156, 0.503]},
    {"box": "red_2", "place": [0.5139, 0.4518]}, {"box": "blue_1", "place": [0.2431, 0.6666]}]', cost: 6.626347,
  lower_bound: 5.115098, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0184}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.486, 0.188]
  red_2:
    color: red
    position: [0.831, 0.547]
  red_3:
    color: red
    position: [0.592, 0.705]
  blue_1:
    color: blue
    position: [0.529, 0.394]
  blue_2:
    color: blue
    position: [0.682, 0.595]
  blue_3:
    color: blue
    position: [0.671, 0.284]
bowls:
  bowl_1:
    center: [0.221, 0.34]
    radius: 0.04
shapes:
- type: circle
  color: red
  center: [0.45, 0.449]
  radius: 0.064
- type: circle
  color: blue
  center: [0.303, 0.664]
  radius: 0.06
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
