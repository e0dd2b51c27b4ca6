task: shape_formation
id: t6_12
tier: 6
seed: 7600013
reference: {answer: '[{"box": "blue_6", "place": [0.7748, 0.3041]}, {"box": "blue_3", "place": [0.792,
    0.527]}, {"box": "green_6", "place": [0.938, 0.2937]}, {"box": "green_4", "place": [1.0377, 0.286]},
    {"box": "green_3", "place": [1.12, 0.2122]}, {"box": "green_2", "place": [1.056, 0.0962]}, {"box":
    "green_1", "place": [0.9563, 0.104]}, {"box": "blue_4", "place": [0.7835, 0.4154]}, {"box": "green_5",
    "place": [0.874, 0.1777]}, {"box": "red_2", "place": [0.2491, 0.4901]}, {"box": "red_1", "place":
    [0.321, 0.589]}, {"box": "blue_2", "place": [0.6911, 0.4785]}, {"box": "red_4", "place": [0.2491,
    0.6879]}, {"box": "red_3", "place": [0.1329, 0.6501]}, {"box": "red_5", "place": [0.1329, 0.5279]},
    {"box": "blue_5", "place": [0.5902, 0.4301]}, {"box": "blue_1", "place": [0.6823, 0.3671]}]', cost: 19.325279,
  lower_bound: 13.752755, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0208}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.373, 0.423]
  red_2:
    color: red
    position: [0.516, 0.043]
  red_3:
    color: red
    position: [0.069, 0.647]
  red_4:
    color: red
    position: [1.064, 0.731]
  red_5:
    color: red
    position: [0.308, 0.306]
  blue_1:
    color: blue
    position: [0.227, 0.064]
  blue_2:
    color: blue
    position: [0.459, 0.635]
  blue_3:
    color: blue
    position: [0.937, 0.559]
  blue_4:
    color: blue
    position: [1.152, 0.38]
  blue_5:
    color: blue
    position: [0.089, 0.089]
  blue_6:
    color: blue
    position: [0.568, 0.074]
  green_1:
    color: green
    position: [0.977, 0.105]
  green_2:
    color: green
    position: [1.126, 0.031]
  green_3:
    color: green
    position: [1.177, 0.652]
  green_4:
    color: green
    position: [1.055, 0.562]
  green_5:
    color: green
    position: [0.921, 0.615]
  green_6:
    color: green
    position: [1.067, 0.779]
bowls:
  bowl_1:
    center: [0.761, 0.738]
    radius: 0.051
  bowl_2:
    center: [1.002, 0.38]
    radius: 0.07
  bowl_3:
    center: [0.943, 0.748]
    radius: 0.047
  bowl_4:
    center: [0.089, 0.379]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [0.217, 0.589]
  radius: 0.104
- type: polygon
  color: blue
  vertices:
  - [0.792, 0.527]
  - [0.59, 0.43]
  - [0.775, 0.304]
- type: polygon
  color: green
  vertices:
  - [0.862, 0.156]
  - [1.036, 0.06]
  - [1.132, 0.234]
  - [0.958, 0.33]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
