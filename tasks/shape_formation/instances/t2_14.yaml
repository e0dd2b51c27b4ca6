task: shape_formation
id: t2_14
tier: 2
seed: 7200015
reference: {answer: '[{"box": "red_3", "place": [0.28605539198333096, 0.05397558245194445]}, {"box": "red_2",
    "place": [0.31402441754805555, 0.140055391983331]}, {"box": "blue_2", "place": [0.3082674151219827,
    0.5979233744553647]}, {"box": "blue_4", "place": [0.3940766255446353, 0.6602674151219827]}, {"box":
    "blue_1", "place": [0.3317325848780173, 0.7460766255446354]}, {"box": "red_4", "place": [0.19997558245194447,
    0.08194460801666902]}, {"box": "red_1", "place": [0.22794460801666902, 0.16802441754805555]}, {"box":
    "blue_3", "place": [0.24592337445536466, 0.6837325848780174]}]', cost: 9.938845, lower_bound: 9.938845,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 3932 expansions) from the phase+hungarian+2opt
    plan, seconds: 7.4417}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.11, 0.24]
  red_2:
    color: red
    position: [0.669, 0.168]
  red_3:
    color: red
    position: [1.031, 0.397]
  red_4:
    color: red
    position: [0.912, 0.596]
  blue_1:
    color: blue
    position: [0.492, 0.64]
  blue_2:
    color: blue
    position: [0.47, 0.186]
  blue_3:
    color: blue
    position: [0.273, 0.225]
  blue_4:
    color: blue
    position: [0.616, 0.567]
bowls:
  bowl_1:
    center: [0.103, 0.685]
    radius: 0.061
  bowl_2:
    center: [0.741, 0.1]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.257, 0.111]
  radius: 0.064
- type: circle
  color: blue
  center: [0.32, 0.672]
  radius: 0.075
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.801, 1.199]
