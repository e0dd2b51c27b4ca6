task: shape_formation
id: t1_06
tier: 1
seed: 7100007
reference: {answer: '[{"box": "red_3", "place": [0.4660040653093779, 0.3546918916037665]}, {"box": "blue_1",
    "place": [0.3577107084432945, 0.6807332102417522]}, {"box": "blue_2", "place": [0.2817679973318781,
    0.749112334461414]}, {"box": "red_1", "place": [0.44619781665026276, 0.44787296540125665]}, {"box":
    "blue_3", "place": [0.26052129422482734, 0.6491544552968337]}, {"box": "red_2", "place": [0.5367981180403593,
    0.41843514299497675]}]', cost: 6.313869, lower_bound: 6.313869, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 141 expansions) from the phase+hungarian+2opt plan, seconds: 0.6689}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.031, 0.778]
  red_2:
    color: red
    position: [0.094, 0.609]
  red_3:
    color: red
    position: [0.13, 0.23]
  blue_1:
    color: blue
    position: [0.453, 0.24]
  blue_2:
    color: blue
    position: [0.325, 0.764]
  blue_3:
    color: blue
    position: [0.308, 0.518]
bowls:
  bowl_1:
    center: [1.102, 0.381]
    radius: 0.062
shapes:
- type: circle
  color: red
  center: [0.483, 0.407]
  radius: 0.055
- type: circle
  color: blue
  center: [0.3, 0.693]
  radius: 0.059
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.826, 1.174]
