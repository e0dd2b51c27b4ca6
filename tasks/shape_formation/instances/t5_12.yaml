task: shape_formation
id: t5_12
tier: 5
seed: 7500013
reference: {answer: '[{"box": "green_2", "place": [0.662, 0.042]}, {"box": "green_1", "place": [0.6293,
    0.1533]}, {"box": "red_1", "place": [0.2443, 0.3586]}, {"box": "blue_2", "place": [0.6861, 0.4668]},
    {"box": "red_3", "place": [0.3386, 0.4435]}, {"box": "blue_6", "place": [0.7281, 0.5526]}, {"box":
    "blue_3", "place": [0.8192, 0.5986]}, {"box": "blue_4", "place": [0.9019, 0.5052]}, {"box": "green_3",
    "place": [0.5967, 0.2647]}, {"box": "blue_1", "place": [0.8599, 0.4194]}, {"box": "green_4", "place":
    [0.564, 0.376]}, {"box": "red_2", "place": [0.287, 0.5595]}, {"box": "red_4", "place": [0.1607, 0.5463]},
    {"box": "blue_5", "place": [0.7688, 0.3734]}, {"box": "red_5", "place": [0.1343, 0.4221]}]', cost: 17.912559,
  lower_bound: 13.461087, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0198}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.552, 0.139]
  red_2:
    color: red
    position: [0.612, 0.734]
  red_3:
    color: red
    position: [0.789, 0.507]
  red_4:
    color: red
    position: [0.163, 0.762]
  red_5:
    color: red
    position: [1.165, 0.151]
  blue_1:
    color: blue
    position: [0.678, 0.121]
  blue_2:
    color: blue
    position: [0.233, 0.512]
  blue_3:
    color: blue
    position: [0.741, 0.668]
  blue_4:
    color: blue
    position: [1.057, 0.538]
  blue_5:
    color: blue
    position: [0.089, 0.057]
  blue_6:
    color: blue
    position: [0.287, 0.703]
  green_1:
    color: green
    position: [1.085, 0.153]
  green_2:
    color: green
    position: [1.063, 0.046]
  green_3:
    color: green
    position: [1.097, 0.3]
  green_4:
    color: green
    position: [0.907, 0.465]
bowls:
  bowl_1:
    center: [0.122, 0.357]
    radius: 0.041
  bowl_2:
    center: [0.752, 0.064]
    radius: 0.048
  bowl_3:
    center: [0.973, 0.698]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.233, 0.466]
  radius: 0.108
- type: polygon
  color: blue
  vertices:
  - [0.926, 0.478]
  - [0.802, 0.618]
  - [0.662, 0.494]
  - [0.786, 0.354]
- type: line
  color: green
  start: [0.564, 0.376]
  end: [0.662, 0.042]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
