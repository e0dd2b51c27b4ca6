task: shape_formation
id: t4_00
tier: 4
seed: 7400001
reference: {answer: '[{"box": "red_3", "place": [0.4377, 0.334]}, {"box": "blue_6", "place": [0.122, 0.5636]},
    {"box": "red_1", "place": [0.3285, 0.3397]}, {"box": "blue_4", "place": [0.0771, 0.6585]}, {"box":
    "red_5", "place": [0.3002, 0.4453]}, {"box": "blue_5", "place": [0.1767, 0.5897]}, {"box": "blue_2",
    "place": [0.2362, 0.6762]}, {"box": "blue_1", "place": [0.1862, 0.7107]}, {"box": "red_2", "place":
    [0.3919, 0.5049]}, {"box": "red_4", "place": [0.4768, 0.4361]}, {"box": "blue_3", "place": [0.0816,
    0.7192]}]', cost: 12.903702, lower_bound: 9.218411, bound_method: 'each box off its outline moved
    once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the least
    start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0131}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.094, 0.085]
  red_2:
    color: red
    position: [0.461, 0.686]
  red_3:
    color: red
    position: [0.374, 0.058]
  red_4:
    color: red
    position: [0.644, 0.517]
  red_5:
    color: red
    position: [0.315, 0.532]
  blue_1:
    color: blue
    position: [0.277, 0.701]
  blue_2:
    color: blue
    position: [0.929, 0.539]
  blue_3:
    color: blue
    position: [1.032, 0.533]
  blue_4:
    color: blue
    position: [0.152, 0.19]
  blue_5:
    color: blue
    position: [0.304, 0.487]
  blue_6:
    color: blue
    position: [0.318, 0.107]
bowls:
  bowl_1:
    center: [0.554, 0.19]
    radius: 0.059
  bowl_2:
    center: [0.148, 0.47]
    radius: 0.067
  bowl_3:
    center: [1.13, 0.449]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.387, 0.412]
  radius: 0.093
- type: polygon
  color: blue
  vertices:
  - [0.137, 0.532]
  - [0.256, 0.705]
  - [0.047, 0.722]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
