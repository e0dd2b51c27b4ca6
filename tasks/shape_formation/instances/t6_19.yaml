task: shape_formation
id: t6_19
tier: 6
seed: 7600020
reference: {answer: '[{"box": "red_3", "place": [0.8591, 0.4063]}, {"box": "green_2", "place": [0.6296,
    0.2903]}, {"box": "blue_6", "place": [0.2581, 0.351]}, {"box": "green_6", "place": [0.5304, 0.4677]},
    {"box": "green_4", "place": [0.6184, 0.4556]}, {"box": "blue_5", "place": [0.1865, 0.1985]}, {"box":
    "red_5", "place": [0.7935, 0.5644]}, {"box": "red_2", "place": [0.899, 0.5727]}, {"box": "blue_4",
    "place": [0.1427, 0.3684]}, {"box": "red_4", "place": [0.7689, 0.4616]}, {"box": "blue_1", "place":
    [0.1318, 0.2271]}, {"box": "green_3", "place": [0.4764, 0.3671]}, {"box": "green_1", "place": [0.5416,
    0.3024]}, {"box": "red_1", "place": [0.9395, 0.475]}, {"box": "green_5", "place": [0.6836, 0.3909]},
    {"box": "blue_2", "place": [0.2598, 0.2893]}, {"box": "blue_3", "place": [0.0897, 0.3359]}]', cost: 19.552539,
  lower_bound: 14.200755, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0348}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.135, 0.099]
  red_2:
    color: red
    position: [1.088, 0.73]
  red_3:
    color: red
    position: [0.818, 0.029]
  red_4:
    color: red
    position: [0.495, 0.24]
  red_5:
    color: red
    position: [0.291, 0.238]
  blue_1:
    color: blue
    position: [1.08, 0.11]
  blue_2:
    color: blue
    position: [0.831, 0.225]
  blue_3:
    color: blue
    position: [0.3, 0.319]
  blue_4:
    color: blue
    position: [1.097, 0.616]
  blue_5:
    color: blue
    position: [0.815, 0.108]
  blue_6:
    color: blue
    position: [0.607, 0.344]
  green_1:
    color: green
    position: [0.541, 0.324]
  green_2:
    color: green
    position: [0.88, 0.211]
  green_3:
    color: green
    position: [0.283, 0.071]
  green_4:
    color: green
    position: [0.67, 0.432]
  green_5:
    color: green
    position: [1.06, 0.524]
  green_6:
    color: green
    position: [0.351, 0.543]
bowls:
  bowl_1:
    center: [0.566, 0.563]
    radius: 0.056
  bowl_2:
    center: [0.143, 0.071]
    radius: 0.068
  bowl_3:
    center: [0.983, 0.256]
    radius: 0.067
  bowl_4:
    center: [0.267, 0.6]
    radius: 0.046
shapes:
- type: circle
  color: red
  center: [0.852, 0.496]
  radius: 0.09
- type: polygon
  color: blue
  vertices:
  - [0.073, 0.379]
  - [0.157, 0.162]
  - [0.304, 0.344]
- type: polygon
  color: green
  vertices:
  - [0.615, 0.263]
  - [0.696, 0.414]
  - [0.545, 0.495]
  - [0.464, 0.344]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
