task: shape_formation
id: t2_04
tier: 2
seed: 7200005
reference: {answer: '[{"box": "blue_3", "place": [0.1404, 0.1292]}, {"box": "red_3", "place": [0.7523,
    0.4037]}, {"box": "blue_4", "place": [0.2308, 0.2084]}, {"box": "blue_2", "place": [0.0612, 0.2196]},
    {"box": "red_4", "place": [0.6957, 0.5017]}, {"box": "blue_1", "place": [0.1516, 0.2988]}, {"box":
    "red_1", "place": [0.7937, 0.5583]}, {"box": "red_2", "place": [0.8503, 0.4603]}]', cost: 10.179148,
  lower_bound: 8.041048, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0188}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.244, 0.547]
  red_2:
    color: red
    position: [1.016, 0.235]
  red_3:
    color: red
    position: [0.284, 0.025]
  red_4:
    color: red
    position: [0.038, 0.484]
  blue_1:
    color: blue
    position: [0.38, 0.516]
  blue_2:
    color: blue
    position: [0.121, 0.349]
  blue_3:
    color: blue
    position: [1.094, 0.06]
  blue_4:
    color: blue
    position: [0.505, 0.403]
bowls:
  bowl_1:
    center: [0.166, 0.487]
    radius: 0.064
  bowl_2:
    center: [0.665, 0.698]
    radius: 0.046
shapes:
- type: circle
  color: red
  center: [0.773, 0.481]
  radius: 0.08
- type: circle
  color: blue
  center: [0.146, 0.214]
  radius: 0.085
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
