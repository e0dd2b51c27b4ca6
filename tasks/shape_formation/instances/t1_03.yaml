task: shape_formation
id: t1_03
tier: 1
seed: 7100004
reference: {answer: '[{"box": "red_2", "place": [0.7671499633431282, 0.7010144474940044]}, {"box": "red_1",
    "place": [0.8456670036447622, 0.6303173868601166]}, {"box": "blue_3", "place": [0.6569292324359565,
    0.5341876728500702]}, {"box": "blue_2", "place": [0.5762126002884159, 0.5604140964483924]}, {"box":
    "blue_1", "place": [0.5938581672756276, 0.4773982307015375]}, {"box": "red_3", "place": [0.7451830330121096,
    0.597668165645879]}]', cost: 7.470256, lower_bound: 7.470256, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 451 expansions) from the phase+hungarian+2opt plan, seconds: 1.9394}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.029, 0.765]
  red_2:
    color: red
    position: [0.068, 0.05]
  red_3:
    color: red
    position: [0.569, 0.217]
  blue_1:
    color: blue
    position: [0.317, 0.451]
  blue_2:
    color: blue
    position: [0.38, 0.589]
  blue_3:
    color: blue
    position: [1.015, 0.326]
bowls:
  bowl_1:
    center: [0.102, 0.391]
    radius: 0.055
shapes:
- type: circle
  color: red
  center: [0.786, 0.643]
  radius: 0.061
- type: circle
  color: blue
  center: [0.609, 0.524]
  radius: 0.049
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.805, 1.195]
