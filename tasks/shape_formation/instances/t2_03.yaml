task: shape_formation
id: t2_03
tier: 2
seed: 7200004
reference: {answer: '[{"box": "blue_2", "place": [0.22520458146424482, 0.1197954185357551]}, {"box": "red_3",
    "place": [0.40304545380809775, 0.47694799777417446]}, {"box": "red_1", "place": [0.4670520022258256,
    0.5650454538080978]}, {"box": "blue_4", "place": [0.22520458146424485, 0.22020458146424488]}, {"box":
    "red_2", "place": [0.3149479977741744, 0.5409545461919023]}, {"box": "red_4", "place": [0.3789545461919022,
    0.6290520022258257]}, {"box": "blue_3", "place": [0.12479541853575513, 0.22020458146424488]}, {"box":
    "blue_1", "place": [0.1247954185357551, 0.11979541853575515]}]', cost: 8.55713, lower_bound: 8.55713,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 1785 expansions) from the phase+hungarian+2opt
    plan, seconds: 7.7446}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.687, 0.305]
  red_2:
    color: red
    position: [0.058, 0.49]
  red_3:
    color: red
    position: [0.494, 0.076]
  red_4:
    color: red
    position: [0.398, 0.745]
  blue_1:
    color: blue
    position: [0.072, 0.164]
  blue_2:
    color: blue
    position: [0.654, 0.219]
  blue_3:
    color: blue
    position: [0.382, 0.564]
  blue_4:
    color: blue
    position: [0.648, 0.777]
bowls:
  bowl_1:
    center: [0.578, 0.123]
    radius: 0.054
  bowl_2:
    center: [1.131, 0.494]
    radius: 0.068
shapes:
- type: circle
  color: red
  center: [0.391, 0.553]
  radius: 0.077
- type: circle
  color: blue
  center: [0.175, 0.17]
  radius: 0.071
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.82, 1.18]
