task: shape_formation
id: t2_00
tier: 2
seed: 7200001
reference: {answer: '[{"box": "blue_1", "place": [0.2155025253169417, 0.4575025253169417]}, {"box": "blue_2",
    "place": [0.2155025253169417, 0.5564974746830583]}, {"box": "blue_4", "place": [0.31449747468305833,
    0.5564974746830583]}, {"box": "red_1", "place": [0.1872674151219827, 0.21107662554463535]}, {"box":
    "red_4", "place": [0.27307662554463535, 0.14873258487801733]}, {"box": "red_3", "place": [0.2107325848780173,
    0.06292337445536468]}, {"box": "blue_3", "place": [0.31449747468305833, 0.4575025253169417]}, {"box":
    "red_2", "place": [0.12492337445536468, 0.1252674151219827]}]', cost: 14.128623, lower_bound: 14.128623,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 902 expansions) from the phase+hungarian+2opt
    plan, seconds: 11.5303}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.505, 0.531]
  red_2:
    color: red
    position: [0.714, 0.558]
  red_3:
    color: red
    position: [1.025, 0.304]
  red_4:
    color: red
    position: [1.168, 0.406]
  blue_1:
    color: blue
    position: [1.119, 0.103]
  blue_2:
    color: blue
    position: [0.83, 0.648]
  blue_3:
    color: blue
    position: [1.018, 0.211]
  blue_4:
    color: blue
    position: [0.496, 0.578]
bowls:
  bowl_1:
    center: [0.317, 0.367]
    radius: 0.069
  bowl_2:
    center: [0.802, 0.236]
    radius: 0.05
shapes:
- type: circle
  color: red
  center: [0.199, 0.137]
  radius: 0.075
- type: circle
  color: blue
  center: [0.265, 0.507]
  radius: 0.07
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.818, 1.182]
