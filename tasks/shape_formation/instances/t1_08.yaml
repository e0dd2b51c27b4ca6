task: shape_formation
id: t1_08
tier: 1
seed: 7100009
reference: {answer: '[{"box": "blue_2", "place": [0.5200040653093779, 0.10369189160376655]}, {"box": "red_2",
    "place": [0.3505820907449422, 0.3764429579169826]}, {"box": "blue_1", "place": [0.5001978166502629,
    0.19687296540125668]}, {"box": "red_1", "place": [0.4418779007018722, 0.36684738162849895]}, {"box":
    "red_3", "place": [0.40454000855318567, 0.4507096604545185]}, {"box": "blue_3", "place": [0.5907981180403593,
    0.16743514299497675]}]', cost: 6.319125, lower_bound: 6.319125, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 33 expansions) from the phase+hungarian+2opt plan, seconds: 0.5238}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.477, 0.156]
  red_2:
    color: red
    position: [0.294, 0.065]
  red_3:
    color: red
    position: [0.878, 0.753]
  blue_1:
    color: blue
    position: [0.153, 0.341]
  blue_2:
    color: blue
    position: [0.39, 0.036]
  blue_3:
    color: blue
    position: [0.465, 0.499]
bowls:
  bowl_1:
    center: [1.085, 0.444]
    radius: 0.051
shapes:
- type: circle
  color: red
  center: [0.399, 0.398]
  radius: 0.053
- type: circle
  color: blue
  center: [0.537, 0.156]
  radius: 0.055
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.819, 1.181]
