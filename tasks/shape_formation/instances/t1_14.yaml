task: shape_formation
id: t1_14
tier: 1
seed: 7100015
reference: {answer: '[{"box": "red_1", "place": [0.4071756411930331, 0.4014387311694467]}, {"box": "blue_3",
    "place": [0.33299999999999996, 0.6120384757729337]}, {"box": "blue_2", "place": [0.333, 0.7159615242270664]},
    {"box": "red_3", "place": [0.4302229123600034, 0.5098676170428899]}, {"box": "red_2", "place": [0.5126014464469636,
    0.43569365178766345]}, {"box": "blue_1", "place": [0.243, 0.664]}]', cost: 6.616579, lower_bound: 6.616579,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 104 expansions) from the phase+hungarian+2opt
    plan, seconds: 1.402}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.486, 0.188]
  red_2:
    color: red
    position: [0.831, 0.547]
  red_3:
    color: red
    position: [0.592, 0.705]
  blue_1:
    color: blue
    position: [0.529, 0.394]
  blue_2:
    color: blue
    position: [0.682, 0.595]
  blue_3:
    color: blue
    position: [0.671, 0.284]
bowls:
  bowl_1:
    center: [0.221, 0.34]
    radius: 0.04
shapes:
- type: circle
  color: red
  center: [0.45, 0.449]
  radius: 0.064
- type: circle
  color: blue
  center: [0.303, 0.664]
  radius: 0.06
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.84, 1.16]
