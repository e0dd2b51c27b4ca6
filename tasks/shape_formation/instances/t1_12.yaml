task: shape_formation
id: t1_12
tier: 1
seed: 7100013
reference: {answer: '[{"box": "red_1", "place": [0.9162229123600034, 0.09213238295711017]}, {"box": "red_2",
    "place": [0.8931756411930332, 0.20056126883055322]}, {"box": "blue_1", "place": [0.6385319293543784,
    0.37208343947340533]}, {"box": "blue_2", "place": [0.615844771799392, 0.47881812400507584]}, {"box":
    "blue_3", "place": [0.7196232988462298, 0.4450984365215188]}, {"box": "red_3", "place": [0.9986014464469636,
    0.16630634821233659]}]', cost: 8.320255, lower_bound: 8.320255, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 94 expansions) from the phase+hungarian+2opt plan, seconds: 0.647}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.293, 0.056]
  red_2:
    color: red
    position: [0.562, 0.201]
  red_3:
    color: red
    position: [0.423, 0.46]
  blue_1:
    color: blue
    position: [0.361, 0.311]
  blue_2:
    color: blue
    position: [0.133, 0.545]
  blue_3:
    color: blue
    position: [0.342, 0.764]
bowls:
  bowl_1:
    center: [0.822, 0.118]
    radius: 0.06
shapes:
- type: circle
  color: red
  center: [0.936, 0.153]
  radius: 0.064
- type: circle
  color: blue
  center: [0.658, 0.432]
  radius: 0.063
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.848, 1.152]
