task: shape_formation
id: t4_10
tier: 4
seed: 7400011
reference: {answer: '[{"box": "blue_4", "place": [0.8852, 0.5216]}, {"box": "blue_2", "place": [0.7888,
    0.4873]}, {"box": "blue_5", "place": [0.923, 0.656]}, {"box": "blue_6", "place": [1.0007, 0.5896]},
    {"box": "red_5", "place": [0.2499, 0.4754]}, {"box": "red_2", "place": [0.2299, 0.3811]}, {"box":
    "blue_1", "place": [0.7878, 0.6213]}, {"box": "blue_3", "place": [0.8064, 0.722]}, {"box": "red_1",
    "place": [0.1664, 0.5236]}, {"box": "red_4", "place": [0.134, 0.371]}, {"box": "red_3", "place": [0.0948,
    0.459]}]', cost: 11.449444, lower_bound: 8.164929, bound_method: 'each box off its outline moved once
    (2 handling + distance to its outline band / v_max), plus home to the nearest box and the least start-to-outline
    gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0153}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.337, 0.635]
  red_2:
    color: red
    position: [0.31, 0.255]
  red_3:
    color: red
    position: [0.094, 0.268]
  red_4:
    color: red
    position: [0.146, 0.322]
  red_5:
    color: red
    position: [1.051, 0.264]
  blue_1:
    color: blue
    position: [0.247, 0.334]
  blue_2:
    color: blue
    position: [0.545, 0.417]
  blue_3:
    color: blue
    position: [0.646, 0.742]
  blue_4:
    color: blue
    position: [0.262, 0.106]
  blue_5:
    color: blue
    position: [0.794, 0.579]
  blue_6:
    color: blue
    position: [1.057, 0.578]
bowls:
  bowl_1:
    center: [0.95, 0.488]
    radius: 0.041
  bowl_2:
    center: [0.638, 0.084]
    radius: 0.05
  bowl_3:
    center: [0.424, 0.236]
    radius: 0.045
shapes:
- type: circle
  color: red
  center: [0.175, 0.442]
  radius: 0.082
- type: polygon
  color: blue
  vertices:
  - [0.789, 0.465]
  - [1.02, 0.601]
  - [0.787, 0.733]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
