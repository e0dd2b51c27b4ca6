task: shape_formation
id: t1_18
tier: 1
seed: 7100019
reference: {answer: '[{"box": "blue_3", "place": [0.3319073800366903, 0.21539558454088795]}, {"box": "red_2",
    "place": [0.2148199704396255, 0.623772768695841]}, {"box": "red_1", "place": [0.14531308230375287,
    0.6863570518799383]}, {"box": "red_3", "place": [0.12586694725662165, 0.5948701794242207]}, {"box":
    "blue_1", "place": [0.24954346968205707, 0.24215724127386973]}, {"box": "blue_2", "place": [0.26754915028125253,
    0.15744717418524232]}]', cost: 7.413439, lower_bound: 7.413439, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 578 expansions) from the phase+hungarian+2opt plan, seconds: 1.4599}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.558, 0.762]
  red_2:
    color: red
    position: [0.878, 0.278]
  red_3:
    color: red
    position: [0.072, 0.722]
  blue_1:
    color: blue
    position: [0.076, 0.465]
  blue_2:
    color: blue
    position: [0.132, 0.192]
  blue_3:
    color: blue
    position: [1.017, 0.521]
bowls:
  bowl_1:
    center: [0.922, 0.51]
    radius: 0.044
shapes:
- type: circle
  color: red
  center: [0.162, 0.635]
  radius: 0.054
- type: circle
  color: blue
  center: [0.283, 0.205]
  radius: 0.05
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.809, 1.191]
