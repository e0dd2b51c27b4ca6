task: shape_formation
id: t7_09
tier: 7
seed: 7700011
reference: {answer: '[{"box": "yellow_4", "place": [0.781, 0.049]}, {"box": "blue_3", "place": [1.0193,
    0.464]}, {"box": "green_1", "place": [0.6933, 0.6033]}, {"box": "yellow_3", "place": [0.677, 0.0917]},
    {"box": "red_5", "place": [0.2555, 0.3765]}, {"box": "green_6", "place": [0.5247, 0.5527]}, {"box":
    "green_5", "place": [0.528, 0.664]}, {"box": "blue_4", "place": [0.8813, 0.6053]}, {"box": "green_3",
    "place": [0.6393, 0.6607]}, {"box": "red_4", "place": [0.3695, 0.4965]}, {"box": "blue_6", "place":
    [0.9634, 0.5902]}, {"box": "blue_1", "place": [1.0734, 0.5277]}, {"box": "blue_2", "place": [0.8823,
    0.4789]}, {"box": "green_4", "place": [0.69, 0.492]}, {"box": "green_2", "place": [0.5787, 0.4953]},
    {"box": "yellow_2", "place": [0.573, 0.1343]}, {"box": "blue_5", "place": [0.9103, 0.4]}, {"box":
    "red_1", "place": [0.3561, 0.3951]}, {"box": "red_2", "place": [0.2771, 0.5405]}, {"box": "red_3",
    "place": [0.2067, 0.4664]}, {"box": "yellow_1", "place": [0.469, 0.177]}]', cost: 19.348705, lower_bound: 15.355693,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0471}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.632, 0.357]
  red_2:
    color: red
    position: [0.237, 0.577]
  red_3:
    color: red
    position: [0.073, 0.697]
  red_4:
    color: red
    position: [0.614, 0.735]
  red_5:
    color: red
    position: [0.661, 0.181]
  blue_1:
    color: blue
    position: [0.924, 0.543]
  blue_2:
    color: blue
    position: [0.775, 0.463]
  blue_3:
    color: blue
    position: [0.808, 0.157]
  blue_4:
    color: blue
    position: [0.534, 0.604]
  blue_5:
    color: blue
    position: [0.75, 0.184]
  blue_6:
    color: blue
    position: [0.368, 0.54]
  green_1:
    color: green
    position: [0.959, 0.424]
  green_2:
    color: green
    position: [0.572, 0.51]
  green_3:
    color: green
    position: [0.656, 0.527]
  green_4:
    color: green
    position: [0.861, 0.438]
  green_5:
    color: green
    position: [0.22, 0.755]
  green_6:
    color: green
    position: [0.303, 0.456]
  yellow_1:
    color: yellow
    position: [0.135, 0.309]
  yellow_2:
    color: yellow
    position: [0.484, 0.505]
  yellow_3:
    color: yellow
    position: [0.612, 0.579]
  yellow_4:
    color: yellow
    position: [0.691, 0.03]
bowls:
  bowl_1:
    center: [0.313, 0.663]
    radius: 0.051
  bowl_2:
    center: [0.459, 0.361]
    radius: 0.06
  bowl_3:
    center: [0.078, 0.114]
    radius: 0.069
  bowl_4:
    center: [1.117, 0.704]
    radius: 0.059
shapes:
- type: circle
  color: red
  center: [0.293, 0.455]
  radius: 0.087
- type: polygon
  color: blue
  vertices:
  - [0.883, 0.384]
  - [1.101, 0.512]
  - [0.881, 0.637]
- type: polygon
  color: green
  vertices:
  - [0.695, 0.659]
  - [0.528, 0.664]
  - [0.523, 0.497]
  - [0.69, 0.492]
- type: line
  color: yellow
  start: [0.469, 0.177]
  end: [0.781, 0.049]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
