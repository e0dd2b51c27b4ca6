task: shape_formation
id: t3_03
tier: 3
seed: 7300004
reference: {answer: '[{"box": "blue_2", "place": [0.9488065044950046, 0.4773070265660265]}, {"box": "blue_5",
    "place": [1.0471934955049953, 0.5092748977982624]}, {"box": "blue_1", "place": [1.0471934955049953,
    0.6127251022017377]}, {"box": "red_2", "place": [0.619290323118303, 0.14172000897921258]}, {"box":
    "red_4", "place": [0.5468643183127153, 0.06459414743441802]}, {"box": "red_1", "place": [0.4511323987960523,
    0.10964216933084561]}, {"box": "red_5", "place": [0.464392823532073, 0.214609239533582]}, {"box":
    "red_3", "place": [0.5683201362408565, 0.23443443472194175]}, {"box": "blue_4", "place": [0.888, 0.561]},
    {"box": "blue_3", "place": [0.9488065044950046, 0.6446929734339736]}]', cost: 9.95773, lower_bound: 9.95773,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 1668 expansions) from the phase+hungarian+2opt
    plan, seconds: 32.5947}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.341, 0.153]
  red_2:
    color: red
    position: [1.096, 0.561]
  red_3:
    color: red
    position: [0.349, 0.443]
  red_4:
    color: red
    position: [0.533, 0.156]
  red_5:
    color: red
    position: [0.17, 0.203]
  blue_1:
    color: blue
    position: [1.154, 0.43]
  blue_2:
    color: blue
    position: [0.98, 0.136]
  blue_3:
    color: blue
    position: [0.855, 0.705]
  blue_4:
    color: blue
    position: [0.45, 0.536]
  blue_5:
    color: blue
    position: [0.951, 0.269]
bowls:
  bowl_1:
    center: [0.124, 0.679]
    radius: 0.064
  bowl_2:
    center: [0.225, 0.273]
    radius: 0.049
  bowl_3:
    center: [0.681, 0.717]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.53, 0.153]
  radius: 0.09
- type: circle
  color: blue
  center: [0.976, 0.561]
  radius: 0.088
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 12.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.819, 1.181]
