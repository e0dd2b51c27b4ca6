task: shape_formation
id: t1_17
tier: 1
seed: 7100018
reference: {answer: '[{"box": "blue_2", "place": [0.4025, 0.46110065359942476]}, {"box": "blue_3", "place":
    [0.323, 0.507]}, {"box": "red_3", "place": [0.7462229123600034, 0.4731323829571102]}, {"box": "red_1",
    "place": [0.8286014464469635, 0.5473063482123366]}, {"box": "blue_1", "place": [0.4025, 0.5528993464005753]},
    {"box": "red_2", "place": [0.7231756411930331, 0.5815612688305533]}]', cost: 6.165044, lower_bound: 6.165044,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 46 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.1893}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.808, 0.501]
  red_2:
    color: red
    position: [0.43, 0.71]
  red_3:
    color: red
    position: [0.303, 0.443]
  blue_1:
    color: blue
    position: [1.094, 0.77]
  blue_2:
    color: blue
    position: [0.444, 0.295]
  blue_3:
    color: blue
    position: [0.231, 0.289]
bowls:
  bowl_1:
    center: [0.386, 0.154]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.766, 0.534]
  radius: 0.064
- type: circle
  color: blue
  center: [0.376, 0.507]
  radius: 0.053
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.819, 1.181]
