task: shape_formation
id: t1_16
tier: 1
seed: 7100017
reference: {answer: '[{"box": "blue_2", "place": [0.4226898216491298, 0.6073505986964305]}, {"box": "blue_3",
    "place": [0.3575330907108735, 0.6970311451568513]}, {"box": "red_2", "place": [0.5489999999999999,
    0.414]}, {"box": "red_3", "place": [0.642, 0.3603064249653648]}, {"box": "blue_1", "place": [0.4677770876399966,
    0.7086182561467184]}, {"box": "red_1", "place": [0.642, 0.46769357503463516]}]', cost: 8.130139, lower_bound: 8.130139,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 73 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.6586}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.74, 0.708]
  red_2:
    color: red
    position: [0.166, 0.607]
  red_3:
    color: red
    position: [0.155, 0.036]
  blue_1:
    color: blue
    position: [1.117, 0.074]
  blue_2:
    color: blue
    position: [0.945, 0.066]
  blue_3:
    color: blue
    position: [0.432, 0.53]
bowls:
  bowl_1:
    center: [1.128, 0.571]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.611, 0.414]
  radius: 0.062
- type: circle
  color: blue
  center: [0.416, 0.671]
  radius: 0.064
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.845, 1.155]
