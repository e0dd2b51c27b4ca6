task: shape_formation
id: t3_19
tier: 3
seed: 7300020
reference: {answer: '[{"box": "red_2", "place": [0.9021934955049953, 0.5892748977982624]}, {"box": "red_3",
    "place": [0.9021934955049953, 0.6927251022017377]}, {"box": "blue_3", "place": [0.4294802665737554,
    0.5389922353378943]}, {"box": "red_1", "place": [0.743, 0.641]}, {"box": "blue_1", "place": [0.5435197334262447,
    0.5760459042661679]}, {"box": "red_4", "place": [0.8038065044950046, 0.5573070265660265]}, {"box":
    "blue_5", "place": [0.5435197334262446, 0.6959540957338323]}, {"box": "blue_4", "place": [0.4294802665737554,
    0.7330077646621057]}, {"box": "blue_2", "place": [0.35900000000000004, 0.6359999999999999]}, {"box":
    "red_5", "place": [0.8038065044950046, 0.7246929734339735]}]', cost: 11.820737, lower_bound: 11.820737,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 2214 expansions) from the phase+hungarian+2opt
    plan, seconds: 4.565}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.074, 0.269]
  red_2:
    color: red
    position: [0.947, 0.161]
  red_3:
    color: red
    position: [1.134, 0.277]
  red_4:
    color: red
    position: [0.755, 0.425]
  red_5:
    color: red
    position: [0.198, 0.662]
  blue_1:
    color: blue
    position: [0.746, 0.486]
  blue_2:
    color: blue
    position: [0.109, 0.451]
  blue_3:
    color: blue
    position: [1.042, 0.5]
  blue_4:
    color: blue
    position: [0.633, 0.726]
  blue_5:
    color: blue
    position: [0.871, 0.481]
bowls:
  bowl_1:
    center: [1.096, 0.183]
    radius: 0.064
  bowl_2:
    center: [0.629, 0.602]
    radius: 0.052
  bowl_3:
    center: [0.195, 0.425]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.831, 0.641]
  radius: 0.088
- type: circle
  color: blue
  center: [0.461, 0.636]
  radius: 0.102
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 14.2
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.819, 1.181]
