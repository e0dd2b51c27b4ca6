task: shape_formation
id: t3_15
tier: 3
seed: 7300016
reference: {answer: '[{"box": "blue_4", "place": [0.5451166388723558, 0.5042435432946631]}, {"box": "red_1",
    "place": [0.6992441985962555, 0.3248119907272863]}, {"box": "red_5", "place": [0.8177558014037444,
    0.2863052367430022]}, {"box": "red_4", "place": [0.8177558014037445, 0.16169476325699791]}, {"box":
    "blue_5", "place": [0.5772754134477076, 0.6294937007953145]}, {"box": "blue_3", "place": [0.4160590525523103,
    0.49612392819477835]}, {"box": "blue_1", "place": [0.36845585227585054, 0.616355887588134]}, {"box":
    "blue_2", "place": [0.46809304285177555, 0.6987829401271098]}, {"box": "red_3", "place": [0.626, 0.22399999999999998]},
    {"box": "red_2", "place": [0.6992441985962555, 0.12318800927271373]}]', cost: 10.476027, lower_bound: 10.476027,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 3374 expansions) from the phase+hungarian+2opt
    plan, seconds: 7.6595}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.757, 0.508]
  red_2:
    color: red
    position: [0.621, 0.183]
  red_3:
    color: red
    position: [0.281, 0.66]
  red_4:
    color: red
    position: [1.124, 0.361]
  red_5:
    color: red
    position: [1.057, 0.687]
  blue_1:
    color: blue
    position: [0.317, 0.534]
  blue_2:
    color: blue
    position: [0.099, 0.695]
  blue_3:
    color: blue
    position: [0.406, 0.488]
  blue_4:
    color: blue
    position: [0.694, 0.03]
  blue_5:
    color: blue
    position: [1.048, 0.281]
bowls:
  bowl_1:
    center: [0.231, 0.266]
    radius: 0.068
  bowl_2:
    center: [1.135, 0.553]
    radius: 0.045
  bowl_3:
    center: [0.514, 0.32]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.732, 0.224]
  radius: 0.106
- type: circle
  color: blue
  center: [0.475, 0.589]
  radius: 0.11
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 12.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.849, 1.151]
