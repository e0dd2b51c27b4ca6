task: shape_formation
id: t1_05
tier: 1
seed: 7100006
reference: {answer: '[{"box": "blue_3", "place": [0.264, 0.36715767664977295]}, {"box": "red_1", "place":
    [0.8961872725414439, 0.14540419858454803]}, {"box": "red_2", "place": [0.9995410196624968, 0.15626711513754837]},
    {"box": "red_3", "place": [0.9572717077960592, 0.061328686277903596]}, {"box": "blue_2", "place":
    [0.264, 0.25284232335022705]}, {"box": "blue_1", "place": [0.165, 0.31]}]', cost: 7.799975, lower_bound: 7.799975,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 215 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.912}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.304, 0.674]
  red_2:
    color: red
    position: [0.869, 0.359]
  red_3:
    color: red
    position: [1.038, 0.523]
  blue_1:
    color: blue
    position: [0.188, 0.334]
  blue_2:
    color: blue
    position: [1.002, 0.095]
  blue_3:
    color: blue
    position: [0.768, 0.779]
bowls:
  bowl_1:
    center: [0.568, 0.528]
    radius: 0.051
shapes:
- type: circle
  color: red
  center: [0.951, 0.121]
  radius: 0.06
- type: circle
  color: blue
  center: [0.231, 0.31]
  radius: 0.066
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.84, 1.16]
