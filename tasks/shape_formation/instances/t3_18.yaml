task: shape_formation
id: t3_18
tier: 3
seed: 7300019
reference: {answer: '[{"box": "red_2", "place": [0.9064889740920582, 0.3802558633008026]}, {"box": "red_1",
    "place": [1.0214675509953715, 0.38748970220797263]}, {"box": "blue_1", "place": [0.469274552520932,
    0.36046934251208396]}, {"box": "blue_4", "place": [0.3952390809418867, 0.28162957293296065]}, {"box":
    "red_4", "place": [0.8640788502093941, 0.4873716089421558]}, {"box": "red_3", "place": [0.9528465290861272,
    0.5608066193859707]}, {"box": "blue_5", "place": [0.4171716948239867, 0.4552440888268738]}, {"box":
    "blue_2", "place": [0.31093488627723015, 0.43497833374543937]}, {"box": "blue_3", "place": [0.29737978543596455,
    0.32767866198264217]}, {"box": "red_5", "place": [1.0501180956170486, 0.49907620616309845]}]', cost: 13.095052,
  lower_bound: 13.095052, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 8994 expansions)
    from the phase+hungarian+2opt plan, seconds: 90.3553}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.51, 0.078]
  red_2:
    color: red
    position: [0.281, 0.053]
  red_3:
    color: red
    position: [0.459, 0.558]
  red_4:
    color: red
    position: [0.331, 0.205]
  red_5:
    color: red
    position: [0.021, 0.178]
  blue_1:
    color: blue
    position: [0.629, 0.154]
  blue_2:
    color: blue
    position: [0.086, 0.378]
  blue_3:
    color: blue
    position: [0.119, 0.308]
  blue_4:
    color: blue
    position: [0.123, 0.154]
  blue_5:
    color: blue
    position: [0.409, 0.449]
bowls:
  bowl_1:
    center: [0.4, 0.374]
    radius: 0.045
  bowl_2:
    center: [0.79, 0.162]
    radius: 0.062
  bowl_3:
    center: [0.792, 0.646]
    radius: 0.055
shapes:
- type: circle
  color: red
  center: [0.959, 0.463]
  radius: 0.098
- type: circle
  color: blue
  center: [0.378, 0.372]
  radius: 0.092
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 15.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.827, 1.173]
