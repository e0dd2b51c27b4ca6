task: shape_formation
id: t2_02
tier: 2
seed: 7200003
reference: {answer: '[{"box": "red_1", "place": [0.5777030704715803, 0.3550464910494133]}, {"box": "blue_1",
    "place": [0.19848110915769546, 0.5278248811801257]}, {"box": "blue_4", "place": [0.12182488118012577,
    0.5835188908423046]}, {"box": "red_3", "place": [0.5070464910494132, 0.4522969295284196]}, {"box":
    "red_2", "place": [0.6749535089505867, 0.42570307047158035]}, {"box": "blue_3", "place": [0.2541751188198742,
    0.6044811091576955]}, {"box": "red_4", "place": [0.6042969295284196, 0.5229535089505867]}, {"box":
    "blue_2", "place": [0.17751889084230454, 0.6601751188198742]}]', cost: 11.062907, lower_bound: 11.062907,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 932 expansions) from the phase+hungarian+2opt
    plan, seconds: 15.8328}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.794, 0.273]
  red_2:
    color: red
    position: [1.081, 0.37]
  red_3:
    color: red
    position: [0.141, 0.24]
  red_4:
    color: red
    position: [1.121, 0.642]
  blue_1:
    color: blue
    position: [0.624, 0.348]
  blue_2:
    color: blue
    position: [1.149, 0.455]
  blue_3:
    color: blue
    position: [0.968, 0.395]
  blue_4:
    color: blue
    position: [0.094, 0.459]
bowls:
  bowl_1:
    center: [0.409, 0.178]
    radius: 0.043
  bowl_2:
    center: [0.558, 0.122]
    radius: 0.054
shapes:
- type: circle
  color: red
  center: [0.591, 0.439]
  radius: 0.085
- type: circle
  color: blue
  center: [0.188, 0.594]
  radius: 0.067
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.809, 1.191]
