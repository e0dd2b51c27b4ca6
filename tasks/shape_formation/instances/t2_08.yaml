task: shape_formation
id: t2_08
tier: 2
seed: 7200009
reference: {answer: '[{"box": "blue_4", "place": [0.9331385642862627, 0.4781385642862628]}, {"box": "blue_3",
    "place": [1.0448614357137374, 0.5898614357137373]}, {"box": "blue_2", "place": [0.9331385642862627,
    0.5898614357137373]}, {"box": "red_3", "place": [0.8642632814828966, 0.2881135605228499]}, {"box":
    "red_4", "place": [0.9241135605228499, 0.20573671851710343]}, {"box": "red_2", "place": [0.8417367185171033,
    0.1458864394771501]}, {"box": "red_1", "place": [0.7818864394771501, 0.22826328148289662]}, {"box":
    "blue_1", "place": [1.0448614357137371, 0.4781385642862627]}]', cost: 10.813159, lower_bound: 10.813159,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 3654 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.1479}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.388, 0.135]
  red_2:
    color: red
    position: [0.917, 0.139]
  red_3:
    color: red
    position: [0.122, 0.513]
  red_4:
    color: red
    position: [0.902, 0.213]
  blue_1:
    color: blue
    position: [0.609, 0.17]
  blue_2:
    color: blue
    position: [0.939, 0.599]
  blue_3:
    color: blue
    position: [0.034, 0.713]
  blue_4:
    color: blue
    position: [0.147, 0.116]
bowls:
  bowl_1:
    center: [1.105, 0.725]
    radius: 0.05
  bowl_2:
    center: [0.998, 0.124]
    radius: 0.047
shapes:
- type: circle
  color: red
  center: [0.853, 0.217]
  radius: 0.072
- type: circle
  color: blue
  center: [0.989, 0.534]
  radius: 0.079
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.823, 1.177]
