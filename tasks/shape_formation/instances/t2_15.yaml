task: shape_formation
id: t2_15
tier: 2
seed: 7200016
reference: {answer: '[{"box": "red_3", "place": [0.7402969295284196, 0.5510464910494133]}, {"box": "red_2",
    "place": [0.7137030704715803, 0.7189535089505867]}, {"box": "red_1", "place": [0.6430464910494132,
    0.6217030704715804]}, {"box": "blue_4", "place": [0.934283504161684, 0.4105032779802056]}, {"box":
    "blue_1", "place": [0.9674967220197944, 0.30828350416168404]}, {"box": "blue_3", "place": [1.0697164958383159,
    0.3414967220197944]}, {"box": "red_4", "place": [0.8109535089505867, 0.6482969295284197]}, {"box":
    "blue_2", "place": [1.0365032779802055, 0.44371649583831596]}]', cost: 9.962026, lower_bound: 9.962026,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 66 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.0911}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.245, 0.776]
  red_2:
    color: red
    position: [0.162, 0.693]
  red_3:
    color: red
    position: [0.514, 0.229]
  red_4:
    color: red
    position: [1.146, 0.422]
  blue_1:
    color: blue
    position: [0.726, 0.125]
  blue_2:
    color: blue
    position: [0.859, 0.671]
  blue_3:
    color: blue
    position: [0.83, 0.049]
  blue_4:
    color: blue
    position: [0.253, 0.549]
bowls:
  bowl_1:
    center: [1.055, 0.269]
    radius: 0.052
  bowl_2:
    center: [0.463, 0.517]
    radius: 0.052
shapes:
- type: circle
  color: red
  center: [0.727, 0.635]
  radius: 0.085
- type: circle
  color: blue
  center: [1.002, 0.376]
  radius: 0.076
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.832, 1.168]
