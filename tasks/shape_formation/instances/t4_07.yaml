task: shape_formation
id: t4_07
tier: 4
seed: 7400008
reference: {answer: '[{"box": "blue_3", "place": [0.4773, 0.6147]}, {"box": "blue_1", "place": [0.3657,
    0.6192]}, {"box": "red_1", "place": [0.2124, 0.2949]}, {"box": "blue_4", "place": [0.3873, 0.5394]},
    {"box": "red_2", "place": [0.367, 0.3153]}, {"box": "blue_2", "place": [0.4974, 0.4988]}, {"box":
    "red_3", "place": [0.3494, 0.2205]}, {"box": "blue_5", "place": [0.4393, 0.4405]}, {"box": "blue_6",
    "place": [0.5569, 0.5933]}, {"box": "red_5", "place": [0.2823, 0.3613]}, {"box": "red_4", "place":
    [0.2539, 0.2079]}]', cost: 13.3969, lower_bound: 9.608241, bound_method: 'each box off its outline
    moved once (2 handling + distance to its outline band / v_max), plus home to the nearest box and the
    least start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt,
  seconds: 0.0154}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.463, 0.725]
  red_2:
    color: red
    position: [0.928, 0.609]
  red_3:
    color: red
    position: [0.98, 0.552]
  red_4:
    color: red
    position: [0.345, 0.275]
  red_5:
    color: red
    position: [0.9, 0.756]
  blue_1:
    color: blue
    position: [0.375, 0.712]
  blue_2:
    color: blue
    position: [0.553, 0.275]
  blue_3:
    color: blue
    position: [0.716, 0.075]
  blue_4:
    color: blue
    position: [0.428, 0.433]
  blue_5:
    color: blue
    position: [0.512, 0.112]
  blue_6:
    color: blue
    position: [1.084, 0.303]
bowls:
  bowl_1:
    center: [0.671, 0.277]
    radius: 0.043
  bowl_2:
    center: [0.577, 0.68]
    radius: 0.061
  bowl_3:
    center: [1.086, 0.526]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [0.293, 0.28]
  radius: 0.082
- type: polygon
  color: blue
  vertices:
  - [0.449, 0.422]
  - [0.568, 0.611]
  - [0.345, 0.62]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
