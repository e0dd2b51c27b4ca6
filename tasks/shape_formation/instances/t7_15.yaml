task: shape_formation
id: t7_15
tier: 7
seed: 7700017
reference: {answer: '[{"box": "red_3", "place": [1.0245, 0.5554]}, {"box": "red_1", "place": [1.0558,
    0.6516]}, {"box": "blue_4", "place": [0.446, 0.598]}, {"box": "red_4", "place": [0.974, 0.711]}, {"box":
    "blue_6", "place": [0.3446, 0.5835]}, {"box": "red_2", "place": [0.8922, 0.6516]}, {"box": "green_1",
    "place": [0.757, 0.547]}, {"box": "yellow_2", "place": [0.289, 0.336]}, {"box": "yellow_1", "place":
    [0.1383, 0.1493]}, {"box": "green_5", "place": [0.639, 0.363]}, {"box": "green_6", "place": [0.773,
    0.329]}, {"box": "yellow_3", "place": [0.2137, 0.2427]}, {"box": "yellow_4", "place": [0.063, 0.056]},
    {"box": "red_5", "place": [0.9235, 0.5554]}, {"box": "green_2", "place": [0.807, 0.463]}, {"box":
    "blue_1", "place": [0.4075, 0.5031]}, {"box": "green_4", "place": [0.623, 0.581]}, {"box": "green_3",
    "place": [0.589, 0.447]}, {"box": "blue_3", "place": [0.3691, 0.4082]}, {"box": "blue_2", "place":
    [0.306, 0.4885]}, {"box": "blue_5", "place": [0.2432, 0.569]}]', cost: 23.539843, lower_bound: 18.205387,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0413}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.939, 0.515]
  red_2:
    color: red
    position: [0.219, 0.402]
  red_3:
    color: red
    position: [0.561, 0.066]
  red_4:
    color: red
    position: [0.335, 0.654]
  red_5:
    color: red
    position: [0.461, 0.022]
  blue_1:
    color: blue
    position: [1.017, 0.155]
  blue_2:
    color: blue
    position: [0.431, 0.237]
  blue_3:
    color: blue
    position: [0.709, 0.047]
  blue_4:
    color: blue
    position: [1.0, 0.685]
  blue_5:
    color: blue
    position: [0.31, 0.218]
  blue_6:
    color: blue
    position: [1.128, 0.652]
  green_1:
    color: green
    position: [0.875, 0.543]
  green_2:
    color: green
    position: [1.024, 0.468]
  green_3:
    color: green
    position: [0.486, 0.355]
  green_4:
    color: green
    position: [0.438, 0.351]
  green_5:
    color: green
    position: [0.369, 0.115]
  green_6:
    color: green
    position: [0.791, 0.117]
  yellow_1:
    color: yellow
    position: [0.214, 0.213]
  yellow_2:
    color: yellow
    position: [0.679, 0.75]
  yellow_3:
    color: yellow
    position: [0.816, 0.268]
  yellow_4:
    color: yellow
    position: [0.104, 0.251]
bowls:
  bowl_1:
    center: [0.146, 0.594]
    radius: 0.041
  bowl_2:
    center: [0.242, 0.119]
    radius: 0.048
  bowl_3:
    center: [0.969, 0.25]
    radius: 0.051
  bowl_4:
    center: [0.681, 0.28]
    radius: 0.046
shapes:
- type: circle
  color: red
  center: [0.974, 0.625]
  radius: 0.086
- type: polygon
  color: blue
  vertices:
  - [0.446, 0.598]
  - [0.243, 0.569]
  - [0.369, 0.408]
- type: polygon
  color: green
  vertices:
  - [0.824, 0.53]
  - [0.623, 0.581]
  - [0.572, 0.38]
  - [0.773, 0.329]
- type: line
  color: yellow
  start: [0.063, 0.056]
  end: [0.289, 0.336]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
