task: shape_formation
id: t4_05
tier: 4
seed: 7400006
reference: {answer: '[{"box": "red_2", "place": [0.3398, 0.5613]}, {"box": "red_4", "place": [0.3002,
    0.6732]}, {"box": "blue_5", "place": [0.4771, 0.2791]}, {"box": "blue_1", "place": [0.399, 0.1717]},
    {"box": "blue_4", "place": [0.2749, 0.1807]}, {"box": "red_3", "place": [0.1478, 0.5563]}, {"box":
    "blue_6", "place": [0.4147, 0.396]}, {"box": "red_5", "place": [0.1815, 0.6701]}, {"box": "blue_2",
    "place": [0.345, 0.2933]}, {"box": "blue_3", "place": [0.5315, 0.1672]}, {"box": "red_1", "place":
    [0.2456, 0.489]}]', cost: 14.62087, lower_bound: 10.469765, bound_method: 'each box off its outline
    moved once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the
    least start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt,
  seconds: 0.0201}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.008, 0.028]
  red_2:
    color: red
    position: [1.055, 0.199]
  red_3:
    color: red
    position: [0.039, 0.255]
  red_4:
    color: red
    position: [0.622, 0.483]
  red_5:
    color: red
    position: [0.713, 0.409]
  blue_1:
    color: blue
    position: [0.436, 0.315]
  blue_2:
    color: blue
    position: [0.061, 0.712]
  blue_3:
    color: blue
    position: [1.084, 0.54]
  blue_4:
    color: blue
    position: [0.144, 0.126]
  blue_5:
    color: blue
    position: [0.878, 0.617]
  blue_6:
    color: blue
    position: [0.465, 0.593]
bowls:
  bowl_1:
    center: [1.103, 0.313]
    radius: 0.042
  bowl_2:
    center: [0.65, 0.698]
    radius: 0.067
  bowl_3:
    center: [0.15, 0.25]
    radius: 0.043
shapes:
- type: circle
  color: red
  center: [0.243, 0.59]
  radius: 0.101
- type: polygon
  color: blue
  vertices:
  - [0.537, 0.167]
  - [0.412, 0.401]
  - [0.272, 0.176]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
