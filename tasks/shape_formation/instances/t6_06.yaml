task: shape_formation
id: t6_06
tier: 6
seed: 7600007
reference: {answer: '[{"box": "green_6", "place": [0.967, 0.4349]}, {"box": "red_2", "place": [0.3957,
    0.2106]}, {"box": "green_5", "place": [1.0517, 0.613]}, {"box": "red_4", "place": [0.2862, 0.2701]},
    {"box": "green_2", "place": [0.837, 0.6064]}, {"box": "red_1", "place": [0.2494, 0.0718]}, {"box":
    "blue_3", "place": [0.7267, 0.3205]}, {"box": "red_3", "place": [0.373, 0.0881]}, {"box": "blue_5",
    "place": [0.614, 0.321]}, {"box": "blue_1", "place": [0.6709, 0.4183]}, {"box": "green_1", "place":
    [0.8802, 0.483]}, {"box": "green_3", "place": [1.095, 0.4896]}, {"box": "blue_6", "place": [0.8388,
    0.3203]}, {"box": "blue_2", "place": [0.7833, 0.4184]}, {"box": "blue_4", "place": [0.7277, 0.5156]},
    {"box": "red_5", "place": [0.1958, 0.1843]}, {"box": "green_4", "place": [0.965, 0.6611]}]', cost: 20.70902,
  lower_bound: 15.41816, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.1023}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.765, 0.671]
  red_2:
    color: red
    position: [0.923, 0.672]
  red_3:
    color: red
    position: [0.939, 0.095]
  red_4:
    color: red
    position: [0.838, 0.746]
  red_5:
    color: red
    position: [0.331, 0.714]
  blue_1:
    color: blue
    position: [0.372, 0.608]
  blue_2:
    color: blue
    position: [0.772, 0.413]
  blue_3:
    color: blue
    position: [0.236, 0.626]
  blue_4:
    color: blue
    position: [0.681, 0.57]
  blue_5:
    color: blue
    position: [0.234, 0.344]
  blue_6:
    color: blue
    position: [1.13, 0.108]
  green_1:
    color: green
    position: [0.731, 0.367]
  green_2:
    color: green
    position: [0.368, 0.349]
  green_3:
    color: green
    position: [0.941, 0.321]
  green_4:
    color: green
    position: [0.185, 0.613]
  green_5:
    color: green
    position: [0.468, 0.218]
  green_6:
    color: green
    position: [0.71, 0.124]
bowls:
  bowl_1:
    center: [1.13, 0.27]
    radius: 0.062
  bowl_2:
    center: [0.441, 0.141]
    radius: 0.051
  bowl_3:
    center: [0.463, 0.695]
    radius: 0.049
  bowl_4:
    center: [0.725, 0.749]
    radius: 0.045
shapes:
- type: circle
  color: red
  center: [0.3, 0.165]
  radius: 0.106
- type: polygon
  color: blue
  vertices:
  - [0.614, 0.321]
  - [0.839, 0.32]
  - [0.728, 0.516]
- type: polygon
  color: green
  vertices:
  - [1.021, 0.685]
  - [0.829, 0.603]
  - [0.911, 0.411]
  - [1.103, 0.493]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
