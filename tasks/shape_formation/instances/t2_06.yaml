task: shape_formation
id: t2_06
tier: 2
seed: 7200007
reference: {answer: '[{"box": "blue_2", "place": [0.8643734389198003, 0.16804318297760107]}, {"box": "blue_4",
    "place": [0.9019568170223989, 0.05237343891980038]}, {"box": "red_1", "place": [0.8934472221513641,
    0.45355277784863585]}, {"box": "red_3", "place": [0.7845527778486359, 0.5624472221513641]}, {"box":
    "red_4", "place": [0.8934472221513641, 0.5624472221513641]}, {"box": "red_2", "place": [0.7845527778486358,
    0.45355277784863585]}, {"box": "blue_3", "place": [0.980043182977601, 0.2056265610801996]}, {"box":
    "blue_1", "place": [1.0176265610801996, 0.0899568170223989]}]', cost: 9.463467, lower_bound: 9.463467,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 6645 expansions) from the phase+hungarian+2opt
    plan, seconds: 13.6824}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.754, 0.055]
  red_2:
    color: red
    position: [0.572, 0.451]
  red_3:
    color: red
    position: [0.374, 0.432]
  red_4:
    color: red
    position: [0.717, 0.603]
  blue_1:
    color: blue
    position: [1.148, 0.188]
  blue_2:
    color: blue
    position: [0.194, 0.116]
  blue_3:
    color: blue
    position: [0.251, 0.171]
  blue_4:
    color: blue
    position: [0.708, 0.104]
bowls:
  bowl_1:
    center: [0.896, 0.675]
    radius: 0.041
  bowl_2:
    center: [0.616, 0.549]
    radius: 0.047
shapes:
- type: circle
  color: red
  center: [0.839, 0.508]
  radius: 0.077
- type: circle
  color: blue
  center: [0.941, 0.129]
  radius: 0.086
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.834, 1.166]
