task: shape_formation
id: t2_01
tier: 2
seed: 7200002
reference: {answer: '[{"box": "red_2", "place": [0.8206898628384834, 0.44331013716151646]}, {"box": "red_3",
    "place": [0.7033101371615166, 0.44331013716151657]}, {"box": "red_4", "place": [0.7033101371615166,
    0.5606898628384834]}, {"box": "blue_1", "place": [1.0226416772618216, 0.5789726210929842]}, {"box":
    "blue_2", "place": [0.9569726210929841, 0.6693583227381783]}, {"box": "blue_3", "place": [1.0473583227381782,
    0.7350273789070159]}, {"box": "red_1", "place": [0.8206898628384834, 0.5606898628384834]}, {"box":
    "blue_4", "place": [1.1130273789070158, 0.6446416772618218]}]', cost: 10.814962, lower_bound: 10.814962,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 864 expansions) from the phase+hungarian+2opt
    plan, seconds: 24.9541}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.887, 0.712]
  red_2:
    color: red
    position: [0.735, 0.131]
  red_3:
    color: red
    position: [0.429, 0.375]
  red_4:
    color: red
    position: [0.509, 0.427]
  blue_1:
    color: blue
    position: [0.334, 0.564]
  blue_2:
    color: blue
    position: [0.511, 0.704]
  blue_3:
    color: blue
    position: [0.453, 0.756]
  blue_4:
    color: blue
    position: [0.105, 0.619]
bowls:
  bowl_1:
    center: [0.848, 0.223]
    radius: 0.048
  bowl_2:
    center: [0.654, 0.192]
    radius: 0.044
shapes:
- type: circle
  color: red
  center: [0.762, 0.502]
  radius: 0.083
- type: circle
  color: blue
  center: [1.035, 0.657]
  radius: 0.079
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.838, 1.162]
