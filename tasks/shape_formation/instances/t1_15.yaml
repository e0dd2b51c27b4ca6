task: shape_formation
id: t1_15
tier: 1
seed: 7100016
reference: {answer: '[{"box": "red_3", "place": [0.14, 0.5782346281956403]}, {"box": "blue_1", "place":
    [0.166, 0.431]}, {"box": "blue_2", "place": [0.265, 0.37384232335022705]}, {"box": "red_1", "place":
    [0.059000000000000004, 0.625]}, {"box": "blue_3", "place": [0.265, 0.48815767664977294]}, {"box":
    "red_2", "place": [0.14, 0.6717653718043597]}]', cost: 7.226373, lower_bound: 7.226373, bound_method: 'A*
    over phase, assignment of boxes to grid points and move order, search exhausted (admissible heuristic)',
  proven: true, solver: A* (optimal after 161 expansions) from the phase+hungarian+2opt plan, seconds: 0.7848}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.386, 0.388]
  red_2:
    color: red
    position: [0.971, 0.647]
  red_3:
    color: red
    position: [1.018, 0.328]
  blue_1:
    color: blue
    position: [0.18, 0.51]
  blue_2:
    color: blue
    position: [0.233, 0.295]
  blue_3:
    color: blue
    position: [0.091, 0.669]
bowls:
  bowl_1:
    center: [0.751, 0.513]
    radius: 0.059
shapes:
- type: circle
  color: red
  center: [0.113, 0.625]
  radius: 0.054
- type: circle
  color: blue
  center: [0.232, 0.431]
  radius: 0.066
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.823, 1.177]
