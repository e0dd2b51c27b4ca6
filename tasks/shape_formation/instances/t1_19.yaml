task: shape_formation
id: t1_19
tier: 1
seed: 7100020
reference: {answer: '[{"box": "red_3", "place": [0.7438535939429886, 0.06430677385937669]}, {"box": "red_2",
    "place": [0.783304951684997, 0.15291597412837848]}, {"box": "red_1", "place": [0.6868414543720144,
    0.1427772520122448]}, {"box": "blue_1", "place": [0.29400000000000004, 0.292430780618347]}, {"box":
    "blue_3", "place": [0.29400000000000004, 0.37556921938165305]}, {"box": "blue_2", "place": [0.22200000000000003,
    0.334]}]', cost: 7.622122, lower_bound: 7.622122, bound_method: 'A* over phase, assignment of boxes
    to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 302 expansions) from the phase+hungarian+2opt plan, seconds: 2.3218}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.9, 0.283]
  red_2:
    color: red
    position: [1.01, 0.337]
  red_3:
    color: red
    position: [1.064, 0.039]
  blue_1:
    color: blue
    position: [0.716, 0.228]
  blue_2:
    color: blue
    position: [0.737, 0.399]
  blue_3:
    color: blue
    position: [0.916, 0.395]
bowls:
  bowl_1:
    center: [0.384, 0.688]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.738, 0.12]
  radius: 0.056
- type: circle
  color: blue
  center: [0.27, 0.334]
  radius: 0.048
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.801, 1.199]
