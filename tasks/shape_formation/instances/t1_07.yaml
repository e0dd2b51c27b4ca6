task: shape_formation
id: t1_07
tier: 1
seed: 7100008
reference: {answer: '[{"box": "blue_2", "place": [0.7718447717993918, 0.31618187599492414]}, {"box": "red_2",
    "place": [0.18718303301210965, 0.549668165645879]}, {"box": "red_3", "place": [0.20914996334312821,
    0.6530144474940044]}, {"box": "red_1", "place": [0.28766700364476216, 0.5823173868601166]}, {"box":
    "blue_1", "place": [0.7945319293543782, 0.42291656052659465]}, {"box": "blue_3", "place": [0.8756232988462297,
    0.3499015634784811]}]', cost: 7.548588, lower_bound: 7.548588, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 725 expansions) from the phase+hungarian+2opt plan, seconds: 3.8755}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.091, 0.711]
  red_2:
    color: red
    position: [0.061, 0.446]
  red_3:
    color: red
    position: [0.147, 0.556]
  blue_1:
    color: blue
    position: [0.163, 0.474]
  blue_2:
    color: blue
    position: [0.081, 0.336]
  blue_3:
    color: blue
    position: [0.451, 0.731]
bowls:
  bowl_1:
    center: [0.498, 0.37]
    radius: 0.067
shapes:
- type: circle
  color: red
  center: [0.228, 0.595]
  radius: 0.061
- type: circle
  color: blue
  center: [0.814, 0.363]
  radius: 0.063
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.843, 1.157]
