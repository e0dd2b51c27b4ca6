task: shape_formation
id: t1_00
tier: 1
seed: 7100001
reference: {answer: '[{"box": "red_2", "place": [0.8780143634567292, 0.7115907252983964]}, {"box": "blue_3",
    "place": [0.949543469682057, 0.31484275872613027]}, {"box": "red_3", "place": [0.937062650869524,
    0.6303177300686401]}, {"box": "blue_1", "place": [0.9675491502812527, 0.39955282581475765]}, {"box":
    "blue_2", "place": [1.0319073800366902, 0.34160441545911197]}, {"box": "red_1", "place": [0.977922985673747,
    0.7220915446329634]}]', cost: 6.710427, lower_bound: 6.710427, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 52 expansions) from the phase+hungarian+2opt plan, seconds: 1.3099}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.115, 0.446]
  red_2:
    color: red
    position: [0.608, 0.178]
  red_3:
    color: red
    position: [0.757, 0.149]
  blue_1:
    color: blue
    position: [0.884, 0.453]
  blue_2:
    color: blue
    position: [0.991, 0.456]
  blue_3:
    color: blue
    position: [0.335, 0.372]
bowls:
  bowl_1:
    center: [0.304, 0.155]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.931, 0.688]
  radius: 0.058
- type: circle
  color: blue
  center: [0.983, 0.352]
  radius: 0.05
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.809, 1.191]
