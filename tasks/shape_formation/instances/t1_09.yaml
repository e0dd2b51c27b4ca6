task: shape_formation
id: t1_09
tier: 1
seed: 7100010
reference: {answer: '[{"box": "blue_3", "place": [0.34299999999999997, 0.522]}, {"box": "blue_2", "place":
    [0.43899999999999995, 0.5774256258422041]}, {"box": "red_1", "place": [0.5206445370164533, 0.19770418234988674]},
    {"box": "red_2", "place": [0.5586869176962471, 0.11225959637620643]}, {"box": "blue_1", "place": [0.439,
    0.46657437415779596]}, {"box": "red_3", "place": [0.46566854528729956, 0.1220362212739068]}]', cost: 8.085695,
  lower_bound: 8.085695, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 109 expansions)
    from the phase+hungarian+2opt plan, seconds: 1.7433}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.614, 0.665]
  red_2:
    color: red
    position: [0.816, 0.529]
  red_3:
    color: red
    position: [0.542, 0.464]
  blue_1:
    color: blue
    position: [0.847, 0.216]
  blue_2:
    color: blue
    position: [0.773, 0.635]
  blue_3:
    color: blue
    position: [1.152, 0.206]
bowls:
  bowl_1:
    center: [0.788, 0.444]
    radius: 0.04
shapes:
- type: circle
  color: red
  center: [0.515, 0.144]
  radius: 0.054
- type: circle
  color: blue
  center: [0.407, 0.522]
  radius: 0.064
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.823, 1.177]
