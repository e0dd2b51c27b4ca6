task: shape_formation
id: t3_11
tier: 3
seed: 7300012
reference: {answer: '[{"box": "red_5", "place": [0.9296138435710581, 0.39166499843150326]}, {"box": "red_1",
    "place": [1.005258781923561, 0.4722186760449554]}, {"box": "blue_5", "place": [0.25223858047687003,
    0.2453359715367999]}, {"box": "red_4", "place": [0.8296271720758769, 0.4387151546344387]}, {"box":
    "blue_3", "place": [0.1482614195231298, 0.21155174398455073]}, {"box": "blue_4", "place": [0.14826141952312993,
    0.3884482560154493]}, {"box": "blue_1", "place": [0.08399999999999999, 0.3]}, {"box": "red_3", "place":
    [0.8434769490223873, 0.5483474279572967]}, {"box": "blue_2", "place": [0.2522385804768701, 0.3546640284632]},
    {"box": "red_2", "place": [0.9520232534071169, 0.5690537429318059]}]', cost: 12.95115, lower_bound: 12.95115,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 587 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.12}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.767, 0.096]
  red_2:
    color: red
    position: [0.178, 0.53]
  red_3:
    color: red
    position: [0.084, 0.678]
  red_4:
    color: red
    position: [0.533, 0.043]
  red_5:
    color: red
    position: [0.627, 0.079]
  blue_1:
    color: blue
    position: [0.115, 0.54]
  blue_2:
    color: blue
    position: [0.623, 0.586]
  blue_3:
    color: blue
    position: [0.84, 0.348]
  blue_4:
    color: blue
    position: [0.137, 0.63]
  blue_5:
    color: blue
    position: [1.101, 0.159]
bowls:
  bowl_1:
    center: [0.288, 0.162]
    radius: 0.062
  bowl_2:
    center: [1.054, 0.69]
    radius: 0.069
  bowl_3:
    center: [0.533, 0.299]
    radius: 0.047
shapes:
- type: circle
  color: red
  center: [0.912, 0.484]
  radius: 0.094
- type: circle
  color: blue
  center: [0.177, 0.3]
  radius: 0.093
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 15.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.828, 1.172]
