task: shape_formation
id: t4_17
tier: 4
seed: 7400018
reference: {answer: '[{"box": "blue_3", "place": [0.479, 0.459]}, {"box": "red_4", "place": [0.2616, 0.4004]},
    {"box": "blue_4", "place": [0.3103, 0.6351]}, {"box": "red_1", "place": [0.167, 0.4619]}, {"box":
    "red_3", "place": [0.0793, 0.3908]}, {"box": "red_5", "place": [0.1197, 0.2855]}, {"box": "red_2",
    "place": [0.2324, 0.2914]}, {"box": "blue_1", "place": [0.3944, 0.5471]}, {"box": "blue_2", "place":
    [0.513, 0.5763]}, {"box": "blue_5", "place": [0.5469, 0.6937]}, {"box": "blue_6", "place": [0.4288,
    0.6646]}]', cost: 14.135142, lower_bound: 10.014419, bound_method: 'each box off its outline moved
    once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the least
    start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0125}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.107, 0.762]
  red_2:
    color: red
    position: [0.182, 0.303]
  red_3:
    color: red
    position: [0.08, 0.433]
  red_4:
    color: red
    position: [1.134, 0.263]
  red_5:
    color: red
    position: [0.07, 0.19]
  blue_1:
    color: blue
    position: [0.366, 0.081]
  blue_2:
    color: blue
    position: [1.051, 0.307]
  blue_3:
    color: blue
    position: [1.119, 0.186]
  blue_4:
    color: blue
    position: [0.307, 0.219]
  blue_5:
    color: blue
    position: [0.9, 0.537]
  blue_6:
    color: blue
    position: [1.103, 0.441]
bowls:
  bowl_1:
    center: [0.84, 0.709]
    radius: 0.05
  bowl_2:
    center: [0.741, 0.471]
    radius: 0.045
  bowl_3:
    center: [1.057, 0.114]
    radius: 0.056
shapes:
- type: circle
  color: red
  center: [0.172, 0.366]
  radius: 0.096
- type: polygon
  color: blue
  vertices:
  - [0.479, 0.459]
  - [0.547, 0.694]
  - [0.31, 0.635]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
