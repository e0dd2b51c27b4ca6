task: shape_formation
id: t1_11
tier: 1
seed: 7100012
reference: {answer: '[{"box": "blue_3", "place": [0.2011499633431282, 0.38898555250599565]}, {"box": "red_3",
    "place": [0.9932229123600033, 0.5848676170428898]}, {"box": "blue_2", "place": [0.27966700364476216,
    0.45968261313988334]}, {"box": "blue_1", "place": [0.17918303301210964, 0.49233183435412103]}, {"box":
    "red_1", "place": [0.970175641193033, 0.4764387311694468]}, {"box": "red_2", "place": [1.0756014464469634,
    0.5106936517876635]}]', cost: 8.227949, lower_bound: 8.227949, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 83 expansions) from the phase+hungarian+2opt plan, seconds: 0.9524}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.177, 0.736]
  red_2:
    color: red
    position: [0.552, 0.548]
  red_3:
    color: red
    position: [0.363, 0.658]
  blue_1:
    color: blue
    position: [0.533, 0.662]
  blue_2:
    color: blue
    position: [0.729, 0.706]
  blue_3:
    color: blue
    position: [0.238, 0.021]
bowls:
  bowl_1:
    center: [0.384, 0.325]
    radius: 0.048
shapes:
- type: circle
  color: red
  center: [1.013, 0.524]
  radius: 0.064
- type: circle
  color: blue
  center: [0.22, 0.447]
  radius: 0.061
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.843, 1.157]
