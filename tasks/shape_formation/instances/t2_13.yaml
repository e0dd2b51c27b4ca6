task: shape_formation
id: t2_13
tier: 2
seed: 7200014
reference: {answer: '[{"box": "blue_3", "place": [0.5259374650165538, 0.5082272209786428]}, {"box": "red_3",
    "place": [0.3252045814642449, 0.7132045814642449]}, {"box": "blue_4", "place": [0.6362272209786428,
    0.5440625349834461]}, {"box": "blue_1", "place": [0.6720625349834461, 0.4337727790213572]}, {"box":
    "red_4", "place": [0.32520458146424486, 0.6127954185357551]}, {"box": "blue_2", "place": [0.5617727790213571,
    0.3979374650165538]}, {"box": "red_1", "place": [0.22479541853575513, 0.6127954185357551]}, {"box":
    "red_2", "place": [0.22479541853575516, 0.7132045814642449]}]', cost: 11.408155, lower_bound: 11.408155,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 714 expansions) from the phase+hungarian+2opt
    plan, seconds: 1.1345}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.475, 0.303]
  red_2:
    color: red
    position: [0.035, 0.46]
  red_3:
    color: red
    position: [1.166, 0.32]
  red_4:
    color: red
    position: [0.963, 0.287]
  blue_1:
    color: blue
    position: [1.145, 0.371]
  blue_2:
    color: blue
    position: [0.409, 0.149]
  blue_3:
    color: blue
    position: [0.473, 0.053]
  blue_4:
    color: blue
    position: [1.129, 0.569]
bowls:
  bowl_1:
    center: [0.64, 0.341]
    radius: 0.054
  bowl_2:
    center: [0.323, 0.085]
    radius: 0.062
shapes:
- type: circle
  color: red
  center: [0.275, 0.663]
  radius: 0.071
- type: circle
  color: blue
  center: [0.599, 0.471]
  radius: 0.082
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.82, 1.18]
