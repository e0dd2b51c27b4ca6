task: shape_formation
id: t3_12
tier: 3
seed: 7300013
reference: {answer: '[{"box": "red_3", "place": [0.28400000000000003, 0.658]}, {"box": "blue_5", "place":
    [0.5816075976263236, 0.12835873936531714]}, {"box": "red_1", "place": [0.3434245384837545, 0.5762091395986169]},
    {"box": "blue_4", "place": [0.6567883868790669, 0.06616378154045345]}, {"box": "blue_3", "place":
    [0.7391714483287248, 0.11844566212717166]}, {"box": "red_5", "place": [0.4395754615162455, 0.6074504683028473]},
    {"box": "blue_2", "place": [0.6175263760167433, 0.21907921781666725]}, {"box": "blue_1", "place":
    [0.7149061911491413, 0.2129525991503905]}, {"box": "red_4", "place": [0.4395754615162455, 0.7085495316971527]},
    {"box": "red_2", "place": [0.3434245384837545, 0.7397908604013832]}]', cost: 12.132742, lower_bound: 12.132742,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 2046 expansions) from the phase+hungarian+2opt
    plan, seconds: 7.4108}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.571, 0.178]
  red_2:
    color: red
    position: [1.111, 0.597]
  red_3:
    color: red
    position: [0.532, 0.066]
  red_4:
    color: red
    position: [0.986, 0.305]
  red_5:
    color: red
    position: [0.867, 0.075]
  blue_1:
    color: blue
    position: [0.825, 0.275]
  blue_2:
    color: blue
    position: [0.388, 0.571]
  blue_3:
    color: blue
    position: [0.681, 0.141]
  blue_4:
    color: blue
    position: [0.398, 0.158]
  blue_5:
    color: blue
    position: [0.065, 0.272]
bowls:
  bowl_1:
    center: [0.771, 0.715]
    radius: 0.061
  bowl_2:
    center: [0.975, 0.149]
    radius: 0.05
  bowl_3:
    center: [0.1, 0.692]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.37, 0.658]
  radius: 0.086
- type: circle
  color: blue
  center: [0.662, 0.149]
  radius: 0.083
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 14.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.808, 1.192]
