task: shape_formation
id: t2_19
tier: 2
seed: 7200020
reference: {answer: '[{"box": "blue_4", "place": [0.33456854249492385, 0.16243145750507623]}, {"box":
    "red_4", "place": [0.9427746032555837, 0.19077460325558387]}, {"box": "blue_1", "place": [0.33456854249492385,
    0.2755685424949238]}, {"box": "red_2", "place": [0.9427746032555837, 0.3152253967444162]}, {"box":
    "blue_3", "place": [0.22143145750507623, 0.2755685424949238]}, {"box": "red_3", "place": [1.067225396744416,
    0.19077460325558382]}, {"box": "red_1", "place": [1.067225396744416, 0.3152253967444162]}, {"box":
    "blue_2", "place": [0.2214314575050762, 0.1624314575050762]}]', cost: 10.774928, lower_bound: 10.774928,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 313 expansions) from the phase+hungarian+2opt
    plan, seconds: 4.9332}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.112, 0.607]
  red_2:
    color: red
    position: [0.701, 0.441]
  red_3:
    color: red
    position: [0.163, 0.406]
  red_4:
    color: red
    position: [0.391, 0.18]
  blue_1:
    color: blue
    position: [0.761, 0.451]
  blue_2:
    color: blue
    position: [1.057, 0.523]
  blue_3:
    color: blue
    position: [0.827, 0.628]
  blue_4:
    color: blue
    position: [0.729, 0.322]
bowls:
  bowl_1:
    center: [0.816, 0.356]
    radius: 0.046
  bowl_2:
    center: [0.658, 0.11]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [1.005, 0.253]
  radius: 0.088
- type: circle
  color: blue
  center: [0.278, 0.219]
  radius: 0.08
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.84, 1.16]
