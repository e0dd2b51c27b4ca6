task: shape_formation
id: t1_04
tier: 1
seed: 7100005
reference: {answer: '[{"box": "red_1", "place": [0.9784999999999999, 0.15156475521456253]}, {"box": "blue_2",
    "place": [1.0926445370164533, 0.49129581765011326]}, {"box": "red_3", "place": [0.9784999999999999,
    0.23643524478543748]}, {"box": "red_2", "place": [0.9049999999999999, 0.194]}, {"box": "blue_1", "place":
    [1.0376685452872996, 0.5669637787260933]}, {"box": "blue_3", "place": [1.130686917696247, 0.5767404036237936]}]',
  cost: 9.587555, lower_bound: 9.587555, bound_method: 'A* over phase, assignment of boxes to grid points
    and move order, search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after
    150 expansions) from the phase+hungarian+2opt plan, seconds: 1.3051}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.208, 0.114]
  red_2:
    color: red
    position: [0.652, 0.265]
  red_3:
    color: red
    position: [0.565, 0.531]
  blue_1:
    color: blue
    position: [0.307, 0.286]
  blue_2:
    color: blue
    position: [0.877, 0.036]
  blue_3:
    color: blue
    position: [0.239, 0.767]
bowls:
  bowl_1:
    center: [0.553, 0.683]
    radius: 0.049
shapes:
- type: circle
  color: red
  center: [0.954, 0.194]
  radius: 0.049
- type: circle
  color: blue
  center: [1.087, 0.545]
  radius: 0.054
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.805, 1.195]
