task: shape_formation
id: t2_05
tier: 2
seed: 7200006
reference: {answer: '[{"box": "red_3", "place": [0.7217981117268619, 0.049960309433579264]}, {"box": "blue_2",
    "place": [0.29679397808777586, 0.4458495044989355]}, {"box": "blue_4", "place": [0.21784950449893548,
    0.5032060219122241]}, {"box": "red_4", "place": [0.6569603094335792, 0.139201888273138]}, {"box":
    "blue_3", "place": [0.3541504955010645, 0.524793978087776]}, {"box": "red_1", "place": [0.746201888273138,
    0.20403969056642074]}, {"box": "red_2", "place": [0.8110396905664208, 0.11479811172686197]}, {"box":
    "blue_1", "place": [0.27520602191222404, 0.5821504955010646]}]', cost: 10.476907, lower_bound: 10.476907,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 332 expansions) from the phase+hungarian+2opt
    plan, seconds: 7.7447}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.152, 0.595]
  red_2:
    color: red
    position: [1.068, 0.391]
  red_3:
    color: red
    position: [0.296, 0.074]
  red_4:
    color: red
    position: [0.08, 0.419]
  blue_1:
    color: blue
    position: [0.944, 0.346]
  blue_2:
    color: blue
    position: [0.679, 0.078]
  blue_3:
    color: blue
    position: [0.758, 0.165]
  blue_4:
    color: blue
    position: [0.256, 0.168]
bowls:
  bowl_1:
    center: [0.649, 0.504]
    radius: 0.064
  bowl_2:
    center: [1.12, 0.706]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.734, 0.127]
  radius: 0.078
- type: circle
  color: blue
  center: [0.286, 0.514]
  radius: 0.069
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.815, 1.185]
