task: shape_formation
id: t1_10
tier: 1
seed: 7100011
reference: {answer: '[{"box": "red_2", "place": [0.7255861046343717, 0.6382060413990107]}, {"box": "blue_3",
    "place": [0.19862329884622976, 0.5760984365215188]}, {"box": "blue_2", "place": [0.11753192935437837,
    0.5030834394734053]}, {"box": "red_3", "place": [0.613619545253231, 0.626437881799927]}, {"box": "red_1",
    "place": [0.6797943501123975, 0.5353560768010622]}, {"box": "blue_1", "place": [0.09484477179939194,
    0.6098181240050757]}]', cost: 7.49047, lower_bound: 7.49047, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 64 expansions) from the phase+hungarian+2opt plan, seconds: 0.8027}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.545, 0.13]
  red_2:
    color: red
    position: [0.725, 0.054]
  red_3:
    color: red
    position: [0.127, 0.409]
  blue_1:
    color: blue
    position: [0.678, 0.402]
  blue_2:
    color: blue
    position: [0.36, 0.46]
  blue_3:
    color: blue
    position: [0.959, 0.535]
bowls:
  bowl_1:
    center: [1.042, 0.327]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [0.673, 0.6]
  radius: 0.065
- type: circle
  color: blue
  center: [0.137, 0.563]
  radius: 0.063
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.848, 1.152]
