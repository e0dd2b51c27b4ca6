task: shape_formation
id: t3_09
tier: 3
seed: 7300010
reference: {answer: '[{"box": "blue_1", "place": [0.5045372248009496, 0.09617167462674038]}, {"box": "blue_4",
    "place": [0.5908905542722779, 0.15097316391643295]}, {"box": "red_3", "place": [0.44846921318760735,
    0.656235583399675]}, {"box": "red_5", "place": [0.35616048168377384, 0.7148164857438293]}, {"box":
    "blue_5", "place": [0.46338306883682734, 0.2564565295186753]}, {"box": "red_1", "place": [0.42128043104662805,
    0.5503422684218515]}, {"box": "blue_3", "place": [0.565455887108136, 0.2500346521214937]}, {"box":
    "blue_2", "place": [0.4257332649818091, 0.16136397981665765]}, {"box": "red_4", "place": [0.3121681080669533,
    0.5434775029283127]}, {"box": "red_2", "place": [0.2719217660150373, 0.6451281595063315]}]', cost: 13.294799,
  lower_bound: 13.294799, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 5469 expansions)
    from the phase+hungarian+2opt plan, seconds: 71.1903}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.777, 0.361]
  red_2:
    color: red
    position: [0.34, 0.44]
  red_3:
    color: red
    position: [0.952, 0.381]
  red_4:
    color: red
    position: [0.293, 0.177]
  red_5:
    color: red
    position: [0.88, 0.692]
  blue_1:
    color: blue
    position: [0.663, 0.075]
  blue_2:
    color: blue
    position: [1.091, 0.464]
  blue_3:
    color: blue
    position: [1.032, 0.533]
  blue_4:
    color: blue
    position: [0.86, 0.259]
  blue_5:
    color: blue
    position: [1.044, 0.632]
bowls:
  bowl_1:
    center: [1.148, 0.362]
    radius: 0.048
  bowl_2:
    center: [0.168, 0.18]
    radius: 0.067
  bowl_3:
    center: [0.199, 0.51]
    radius: 0.044
shapes:
- type: circle
  color: red
  center: [0.362, 0.622]
  radius: 0.093
- type: circle
  color: blue
  center: [0.51, 0.183]
  radius: 0.087
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 16.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.817, 1.183]
