task: shape_formation
id: t2_17
tier: 2
seed: 7200018
reference: {answer: '[{"box": "blue_2", "place": [0.459956817022399, 0.5503734389198004]}, {"box": "red_4",
    "place": [0.7740957376870328, 0.5060773326114195]}, {"box": "red_3", "place": [0.8759226673885805,
    0.43209573768703274]}, {"box": "blue_4", "place": [0.5756265610801996, 0.5879568170223989]}, {"box":
    "blue_3", "place": [0.4223734389198004, 0.666043182977601]}, {"box": "red_1", "place": [0.9499042623129672,
    0.5339226673885805]}, {"box": "blue_1", "place": [0.538043182977601, 0.7036265610801996]}, {"box":
    "red_2", "place": [0.8480773326114195, 0.6079042623129672]}]', cost: 10.979748, lower_bound: 10.979748,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 197 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.6449}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.304, 0.649]
  red_2:
    color: red
    position: [0.2, 0.77]
  red_3:
    color: red
    position: [0.035, 0.32]
  red_4:
    color: red
    position: [0.239, 0.567]
  blue_1:
    color: blue
    position: [1.081, 0.727]
  blue_2:
    color: blue
    position: [0.465, 0.191]
  blue_3:
    color: blue
    position: [0.18, 0.635]
  blue_4:
    color: blue
    position: [0.675, 0.143]
bowls:
  bowl_1:
    center: [0.623, 0.499]
    radius: 0.069
  bowl_2:
    center: [0.984, 0.181]
    radius: 0.046
shapes:
- type: circle
  color: red
  center: [0.862, 0.52]
  radius: 0.089
- type: circle
  color: blue
  center: [0.499, 0.627]
  radius: 0.086
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.851, 1.149]
