task: shape_formation
id: t4_13
tier: 4
seed: 7400014
reference: {answer: '[{"box": "blue_6", "place": [0.5432506314954147, 0.49505164188807826]}, {"box": "blue_2",
    "place": [0.49531379988481594, 0.6846521820330692]}, {"box": "red_1", "place": [1.03559536700801,
    0.3647987262996837]}, {"box": "red_5", "place": [1.1368372015606016, 0.3005487043738372]}, {"box":
    "blue_1", "place": [0.6122696626126504, 0.703145203062684]}, {"box": "blue_5", "place": [0.397417603268059,
    0.6588400067025312]}, {"box": "red_3", "place": [0.9432045175648797, 0.28836636849081515]}, {"box":
    "blue_4", "place": [0.585756946449562, 0.6055680607688612]}, {"box": "red_4", "place": [0.9873456669121424,
    0.17687855159879445]}, {"box": "blue_3", "place": [0.471934654179607, 0.5668189505433041]}, {"box":
    "red_2", "place": [1.1070172469543664, 0.18440764923686953]}]', cost: 14.916737, lower_bound: 14.099049,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.5133}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.726, 0.731]
  red_2:
    color: red
    position: [0.325, 0.502]
  red_3:
    color: red
    position: [0.062, 0.746]
  red_4:
    color: red
    position: [0.302, 0.448]
  red_5:
    color: red
    position: [1.1, 0.541]
  blue_1:
    color: blue
    position: [0.86, 0.636]
  blue_2:
    color: blue
    position: [0.546, 0.295]
  blue_3:
    color: blue
    position: [0.255, 0.113]
  blue_4:
    color: blue
    position: [0.853, 0.348]
  blue_5:
    color: blue
    position: [0.033, 0.192]
  blue_6:
    color: blue
    position: [0.586, 0.182]
bowls:
  bowl_1:
    center: [0.986, 0.643]
    radius: 0.05
  bowl_2:
    center: [0.735, 0.401]
    radius: 0.052
  bowl_3:
    center: [0.301, 0.266]
    radius: 0.043
shapes:
- type: circle
  color: red
  center: [1.042, 0.263]
  radius: 0.102
- type: polygon
  color: blue
  vertices:
  - [0.539, 0.484]
  - [0.624, 0.705]
  - [0.39, 0.668]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 18.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.831, 1.169]
