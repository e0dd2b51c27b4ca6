task: shape_formation
id: t3_02
tier: 3
seed: 7300003
reference: {answer: '[{"box": "red_2", "place": [0.4399255127731581, 0.3997889876764024]}, {"box": "blue_2",
    "place": [0.6393616017592365, 0.5593901820733604]}, {"box": "blue_3", "place": [0.8112043669031098,
    0.6684449169770095]}, {"box": "red_4", "place": [0.5212035848327623, 0.48634134341000523]}, {"box":
    "blue_4", "place": [0.7362814144103634, 0.4792111400581749]}, {"box": "blue_1", "place": [0.8424860839900429,
    0.5466106728627395]}, {"box": "red_3", "place": [0.4640037084480723, 0.5903875322990679]}, {"box":
    "red_1", "place": [0.3473741686304374, 0.5681392576987976]}, {"box": "red_5", "place": [0.3324930253155698,
    0.4503428789157267]}, {"box": "blue_5", "place": [0.6856665329372473, 0.6763430880287156]}]', cost: 11.750787,
  lower_bound: 11.750787, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 1541 expansions)
    from the phase+hungarian+2opt plan, seconds: 13.6811}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.208, 0.589]
  red_2:
    color: red
    position: [0.521, 0.048]
  red_3:
    color: red
    position: [1.15, 0.426]
  red_4:
    color: red
    position: [1.037, 0.765]
  red_5:
    color: red
    position: [0.11, 0.366]
  blue_1:
    color: blue
    position: [0.917, 0.229]
  blue_2:
    color: blue
    position: [0.251, 0.265]
  blue_3:
    color: blue
    position: [0.542, 0.515]
  blue_4:
    color: blue
    position: [0.541, 0.099]
  blue_5:
    color: blue
    position: [0.205, 0.239]
bowls:
  bowl_1:
    center: [0.421, 0.178]
    radius: 0.059
  bowl_2:
    center: [0.843, 0.278]
    radius: 0.053
  bowl_3:
    center: [0.937, 0.536]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.421, 0.499]
  radius: 0.101
- type: circle
  color: blue
  center: [0.743, 0.586]
  radius: 0.107
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 14.2
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.842, 1.158]
