task: shape_formation
id: t1_01
tier: 1
seed: 7100002
reference: {answer: '[{"box": "red_1", "place": [0.6108581672756276, 0.3563982307015375]}, {"box": "red_2",
    "place": [0.6739292324359565, 0.41318767285007024]}, {"box": "blue_3", "place": [0.2317544132418269,
    0.17114903362338768]}, {"box": "red_3", "place": [0.5932126002884159, 0.43941409644839236]}, {"box":
    "blue_2", "place": [0.15838603132062798, 0.23721022142882375]}, {"box": "blue_1", "place": [0.13785955543754505,
    0.14064074494778853]}]', cost: 8.845175, lower_bound: 8.845175, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 127 expansions) from the phase+hungarian+2opt plan, seconds: 0.937}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.899, 0.054]
  red_2:
    color: red
    position: [0.915, 0.317]
  red_3:
    color: red
    position: [0.35, 0.769]
  blue_1:
    color: blue
    position: [0.08, 0.775]
  blue_2:
    color: blue
    position: [0.874, 0.738]
  blue_3:
    color: blue
    position: [0.918, 0.561]
bowls:
  bowl_1:
    center: [0.981, 0.733]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [0.626, 0.403]
  radius: 0.049
- type: circle
  color: blue
  center: [0.176, 0.183]
  radius: 0.057
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.805, 1.195]
