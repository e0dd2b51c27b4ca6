task: shape_formation
id: t3_04
tier: 3
seed: 7300005
reference: {answer: '[{"box": "red_4", "place": [0.28721147013144777, 0.39146667664356954]}, {"box": "blue_4",
    "place": [0.9638134509836448, 0.41469981834784425]}, {"box": "red_2", "place": [0.23057792915650727,
    0.494482705246602]}, {"box": "blue_1", "place": [0.9476062651951751, 0.5429929041511886]}, {"box":
    "blue_3", "place": [1.0646119446044298, 0.5980515975801557]}, {"box": "blue_5", "place": [1.1531326171445926,
    0.5037866556920735]}, {"box": "red_5", "place": [0.11510313725785883, 0.47245471059286887]}, {"box":
    "blue_2", "place": [1.090835722072158, 0.39046902422873786]}, {"box": "red_1", "place": [0.20673813145857242,
    0.30577127492713113]}, {"box": "red_3", "place": [0.10036933199561365, 0.3558246325898285]}]', cost: 13.123999,
  lower_bound: 13.123999, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 646 expansions)
    from the phase+hungarian+2opt plan, seconds: 18.4858}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.132, 0.216]
  red_2:
    color: red
    position: [0.731, 0.721]
  red_3:
    color: red
    position: [0.134, 0.124]
  red_4:
    color: red
    position: [1.034, 0.249]
  red_5:
    color: red
    position: [1.125, 0.707]
  blue_1:
    color: blue
    position: [0.292, 0.582]
  blue_2:
    color: blue
    position: [0.196, 0.445]
  blue_3:
    color: blue
    position: [0.942, 0.706]
  blue_4:
    color: blue
    position: [0.336, 0.444]
  blue_5:
    color: blue
    position: [1.061, 0.73]
bowls:
  bowl_1:
    center: [0.962, 0.181]
    radius: 0.063
  bowl_2:
    center: [0.797, 0.217]
    radius: 0.05
  bowl_3:
    center: [0.478, 0.519]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.188, 0.404]
  radius: 0.1
- type: circle
  color: blue
  center: [1.044, 0.49]
  radius: 0.11
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 15.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.84, 1.16]
