task: shape_formation
id: t2_10
tier: 2
seed: 7200011
reference: {answer: '[{"box": "blue_4", "place": [0.800168240227615, 0.16180025786131605]}, {"box": "blue_1",
    "place": [0.854199742138684, 0.236168240227615]}, {"box": "red_4", "place": [0.7251012488634451, 0.6655802840520632]},
    {"box": "red_2", "place": [0.6644197159479369, 0.7491012488634451]}, {"box": "blue_3", "place": [0.7798317597723851,
    0.29019974213868394]}, {"box": "red_1", "place": [0.6415802840520631, 0.604898751136555]}, {"box":
    "red_3", "place": [0.580898751136555, 0.6884197159479369]}, {"box": "blue_2", "place": [0.7258002578613161,
    0.215831759772385]}]', cost: 9.244015, lower_bound: 9.244015, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 371 expansions) from the phase+hungarian+2opt plan, seconds: 0.5903}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.72, 0.511]
  red_2:
    color: red
    position: [1.055, 0.713]
  red_3:
    color: red
    position: [0.643, 0.512]
  red_4:
    color: red
    position: [0.899, 0.34]
  blue_1:
    color: blue
    position: [1.152, 0.28]
  blue_2:
    color: blue
    position: [0.353, 0.736]
  blue_3:
    color: blue
    position: [0.605, 0.733]
  blue_4:
    color: blue
    position: [0.266, 0.563]
bowls:
  bowl_1:
    center: [0.605, 0.35]
    radius: 0.064
  bowl_2:
    center: [0.11, 0.344]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.653, 0.677]
  radius: 0.073
- type: circle
  color: blue
  center: [0.79, 0.226]
  radius: 0.065
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.804, 1.196]
