task: shape_formation
id: t6_04
tier: 6
seed: 7600005
reference: {answer: '[{"box": "green_1", "place": [0.7301, 0.0876]}, {"box": "red_4", "place": [0.4211,
    0.5944]}, {"box": "red_3", "place": [0.2285, 0.6301]}, {"box": "red_1", "place": [0.3633, 0.488]},
    {"box": "blue_6", "place": [0.713, 0.5471]}, {"box": "green_5", "place": [0.7046, 0.2449]}, {"box":
    "blue_4", "place": [0.7922, 0.6392]}, {"box": "red_2", "place": [0.3378, 0.6823]}, {"box": "green_3",
    "place": [0.6706, 0.1429]}, {"box": "red_5", "place": [0.2443, 0.5101]}, {"box": "blue_1", "place":
    [0.6042, 0.5621]}, {"box": "blue_3", "place": [0.6727, 0.6616]}, {"box": "blue_5", "place": [0.7402,
    0.7483]}, {"box": "green_4", "place": [0.7939, 0.2364]}, {"box": "green_2", "place": [0.8534, 0.1811]},
    {"box": "blue_2", "place": [0.8335, 0.5376]}, {"box": "green_6", "place": [0.8194, 0.0791]}]', cost: 18.430238,
  lower_bound: 13.133101, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0168}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.438, 0.43]
  red_2:
    color: red
    position: [0.785, 0.478]
  red_3:
    color: red
    position: [0.349, 0.515]
  red_4:
    color: red
    position: [1.057, 0.178]
  red_5:
    color: red
    position: [0.428, 0.157]
  blue_1:
    color: blue
    position: [0.153, 0.155]
  blue_2:
    color: blue
    position: [1.164, 0.061]
  blue_3:
    color: blue
    position: [0.647, 0.621]
  blue_4:
    color: blue
    position: [0.719, 0.416]
  blue_5:
    color: blue
    position: [1.081, 0.676]
  blue_6:
    color: blue
    position: [0.545, 0.412]
  green_1:
    color: green
    position: [0.764, 0.146]
  green_2:
    color: green
    position: [0.863, 0.251]
  green_3:
    color: green
    position: [0.129, 0.358]
  green_4:
    color: green
    position: [0.927, 0.582]
  green_5:
    color: green
    position: [0.638, 0.493]
  green_6:
    color: green
    position: [1.143, 0.599]
bowls:
  bowl_1:
    center: [1.041, 0.369]
    radius: 0.066
  bowl_2:
    center: [0.254, 0.714]
    radius: 0.059
  bowl_3:
    center: [0.104, 0.527]
    radius: 0.052
  bowl_4:
    center: [0.615, 0.076]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.319, 0.581]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.841, 0.537]
  - [0.737, 0.755]
  - [0.6, 0.556]
- type: polygon
  color: green
  vertices:
  - [0.864, 0.213]
  - [0.711, 0.264]
  - [0.66, 0.111]
  - [0.813, 0.06]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
