task: shape_formation
id: t7_10
tier: 7
seed: 7700011
reference: {answer: '[{"box": "yellow_4", "place": [0.781, 0.04899999999999999]}, {"box": "blue_3", "place":
    [1.0029693867706118, 0.45444074085613906]}, {"box": "green_1", "place": [0.6933333333333332, 0.6033333333333334]},
    {"box": "yellow_3", "place": [0.677, 0.09166666666666666]}, {"box": "red_5", "place": [0.24638306883682723,
    0.38154347048132475]}, {"box": "green_6", "place": [0.5246666666666667, 0.5526666666666666]}, {"box":
    "green_5", "place": [0.528, 0.664]}, {"box": "blue_4", "place": [0.8811004602787589, 0.624291774737002]},
    {"box": "green_3", "place": [0.6393333333333333, 0.6606666666666667]}, {"box": "red_4", "place": [0.37389055427227785,
    0.487026836083567]}, {"box": "blue_6", "place": [0.979913450800576, 0.5807991756814909]}, {"box":
    "blue_1", "place": [1.089876496624003, 0.5183201723727255]}, {"box": "blue_2", "place": [0.8821002180267805,
    0.4978224196122642]}, {"box": "green_4", "place": [0.69, 0.492]}, {"box": "green_2", "place": [0.5786666666666667,
    0.49533333333333335]}, {"box": "yellow_2", "place": [0.573, 0.13433333333333333]}, {"box": "blue_5",
    "place": [0.8939063078882374, 0.39040370371419447]}, {"box": "red_1", "place": [0.34845588710813596,
    0.38796534787850634]}, {"box": "red_2", "place": [0.28753722480094973, 0.5418283253732596]}, {"box":
    "red_3", "place": [0.2087332649818091, 0.4766360201833424]}, {"box": "yellow_1", "place": [0.469,
    0.177]}]', cost: 19.410797, lower_bound: 17.815389, bound_method: 'the larger of the least f-value
    left open by A* after 200000 expansions and: each box moved once (2 handling + distance to its outline
    / v_max), home to the nearest box, the least start-to-outline distance per later empty leg', proven: false,
  solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan, seconds: 2.3466}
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
t_max: 23.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.817, 1.183]
