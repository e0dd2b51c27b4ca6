task: shape_formation
id: t2_12
tier: 2
seed: 7200013
reference: {answer: '[{"box": "blue_1", "place": [0.8035028265226594, 0.561482432395612]}, {"box": "blue_4",
    "place": [0.920517567604388, 0.5995028265226594]}, {"box": "red_4", "place": [0.4040244175480555,
    0.482944608016669]}, {"box": "red_1", "place": [0.31794460801666896, 0.45497558245194447]}, {"box":
    "red_3", "place": [0.28997558245194444, 0.541055391983331]}, {"box": "red_2", "place": [0.376055391983331,
    0.5690244175480555]}, {"box": "blue_3", "place": [0.765482432395612, 0.6784971734773406]}, {"box":
    "blue_2", "place": [0.8824971734773406, 0.716517567604388]}]', cost: 9.590057, lower_bound: 9.590057,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 1771 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.0706}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.138, 0.276]
  red_2:
    color: red
    position: [0.066, 0.545]
  red_3:
    color: red
    position: [0.181, 0.525]
  red_4:
    color: red
    position: [0.606, 0.132]
  blue_1:
    color: blue
    position: [0.293, 0.091]
  blue_2:
    color: blue
    position: [0.51, 0.649]
  blue_3:
    color: blue
    position: [0.08, 0.643]
  blue_4:
    color: blue
    position: [0.879, 0.292]
bowls:
  bowl_1:
    center: [0.978, 0.064]
    radius: 0.047
  bowl_2:
    center: [0.569, 0.454]
    radius: 0.056
shapes:
- type: circle
  color: red
  center: [0.347, 0.512]
  radius: 0.064
- type: circle
  color: blue
  center: [0.843, 0.639]
  radius: 0.087
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.801, 1.199]
