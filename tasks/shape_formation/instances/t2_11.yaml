task: shape_formation
id: t2_11
tier: 2
seed: 7200012
reference: {answer: '[{"box": "red_2", "place": [0.9731554519681771, 0.6038647980218781]}, {"box": "red_3",
    "place": [1.0098647980218782, 0.716844548031823]}, {"box": "blue_1", "place": [0.9826238456605013,
    0.31837615433949873]}, {"box": "blue_4", "place": [1.0773761543394986, 0.31837615433949873]}, {"box":
    "blue_2", "place": [1.0773761543394986, 0.2236238456605013]}, {"box": "blue_3", "place": [0.9826238456605013,
    0.22362384566050134]}, {"box": "red_1", "place": [1.0861352019781219, 0.5671554519681771]}, {"box":
    "red_4", "place": [1.122844548031823, 0.6801352019781219]}]', cost: 11.990271, lower_bound: 11.990271,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 982 expansions) from the phase+hungarian+2opt
    plan, seconds: 1.6328}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.717, 0.038]
  red_2:
    color: red
    position: [0.031, 0.034]
  red_3:
    color: red
    position: [0.18, 0.166]
  red_4:
    color: red
    position: [1.026, 0.366]
  blue_1:
    color: blue
    position: [0.383, 0.439]
  blue_2:
    color: blue
    position: [0.957, 0.064]
  blue_3:
    color: blue
    position: [0.899, 0.028]
  blue_4:
    color: blue
    position: [0.707, 0.271]
bowls:
  bowl_1:
    center: [0.279, 0.725]
    radius: 0.041
  bowl_2:
    center: [0.858, 0.486]
    radius: 0.043
shapes:
- type: circle
  color: red
  center: [1.048, 0.642]
  radius: 0.084
- type: circle
  color: blue
  center: [1.03, 0.271]
  radius: 0.067
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.809, 1.191]
