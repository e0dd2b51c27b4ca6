task: shape_formation
id: t5_16
tier: 5
seed: 7500017
reference: {answer: '[{"box": "blue_4", "place": [0.6233, 0.449]}, {"box": "green_4", "place": [0.5033,
    0.7153]}, {"box": "green_3", "place": [0.3667, 0.7227]}, {"box": "red_5", "place": [0.2, 0.2687]},
    {"box": "green_1", "place": [0.23, 0.73]}, {"box": "red_3", "place": [0.1435, 0.171]}, {"box": "blue_5",
    "place": [0.622, 0.5283]}, {"box": "blue_3", "place": [0.7, 0.609]}, {"box": "green_2", "place": [0.64,
    0.708]}, {"box": "red_2", "place": [0.3103, 0.2452]}, {"box": "blue_2", "place": [0.704, 0.371]},
    {"box": "blue_6", "place": [0.782, 0.4517]}, {"box": "blue_1", "place": [0.7807, 0.531]}, {"box":
    "red_4", "place": [0.3221, 0.133]}, {"box": "red_1", "place": [0.219, 0.0871]}]', cost: 16.802839,
  lower_bound: 12.566559, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0451}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.547, 0.411]
  red_2:
    color: red
    position: [0.628, 0.64]
  red_3:
    color: red
    position: [0.143, 0.582]
  red_4:
    color: red
    position: [1.026, 0.339]
  red_5:
    color: red
    position: [0.207, 0.759]
  blue_1:
    color: blue
    position: [1.088, 0.025]
  blue_2:
    color: blue
    position: [0.67, 0.175]
  blue_3:
    color: blue
    position: [0.848, 0.752]
  blue_4:
    color: blue
    position: [0.522, 0.042]
  blue_5:
    color: blue
    position: [0.261, 0.076]
  blue_6:
    color: blue
    position: [0.789, 0.306]
  green_1:
    color: green
    position: [0.373, 0.583]
  green_2:
    color: green
    position: [0.997, 0.71]
  green_3:
    color: green
    position: [0.363, 0.639]
  green_4:
    color: green
    position: [0.699, 0.407]
bowls:
  bowl_1:
    center: [0.337, 0.358]
    radius: 0.067
  bowl_2:
    center: [0.911, 0.073]
    radius: 0.052
  bowl_3:
    center: [0.333, 0.513]
    radius: 0.048
shapes:
- type: circle
  color: red
  center: [0.239, 0.181]
  radius: 0.096
- type: polygon
  color: blue
  vertices:
  - [0.704, 0.371]
  - [0.821, 0.492]
  - [0.7, 0.609]
  - [0.583, 0.488]
- type: line
  color: green
  start: [0.23, 0.73]
  end: [0.64, 0.708]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
