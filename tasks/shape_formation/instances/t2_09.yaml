task: shape_formation
id: t2_09
tier: 2
seed: 7200010
reference: {answer: '[{"box": "blue_3", "place": [0.2299669914110089, 0.45796699141100894]}, {"box": "red_2",
    "place": [0.8479565237342492, 0.30014130648098697]}, {"box": "red_1", "place": [0.8798586935190131,
    0.20195652373424916]}, {"box": "blue_2", "place": [0.33603300858899104, 0.45796699141100894]}, {"box":
    "red_4", "place": [0.9780434762657508, 0.2338586935190131]}, {"box": "blue_4", "place": [0.33603300858899104,
    0.5640330085889911]}, {"box": "blue_1", "place": [0.2299669914110089, 0.5640330085889911]}, {"box":
    "red_3", "place": [0.9461413064809869, 0.33204347626575087]}]', cost: 11.263283, lower_bound: 11.263283,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 308 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.5079}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.467, 0.438]
  red_2:
    color: red
    position: [0.057, 0.519]
  red_3:
    color: red
    position: [0.064, 0.728]
  red_4:
    color: red
    position: [0.087, 0.115]
  blue_1:
    color: blue
    position: [0.139, 0.6]
  blue_2:
    color: blue
    position: [0.802, 0.028]
  blue_3:
    color: blue
    position: [0.347, 0.101]
  blue_4:
    color: blue
    position: [1.111, 0.106]
bowls:
  bowl_1:
    center: [0.167, 0.359]
    radius: 0.042
  bowl_2:
    center: [0.211, 0.109]
    radius: 0.049
shapes:
- type: circle
  color: red
  center: [0.913, 0.267]
  radius: 0.073
- type: circle
  color: blue
  center: [0.283, 0.511]
  radius: 0.075
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.825, 1.175]
