task: shape_formation
id: t3_17
tier: 3
seed: 7300018
reference: {answer: '[{"box": "red_2", "place": [0.373455887108136, 0.20396534787850634]}, {"box": "blue_1",
    "place": [0.6431031372578588, 0.4155452894071311]}, {"box": "blue_3", "place": [0.7585779291565072,
    0.39351729475339803]}, {"box": "blue_5", "place": [0.8152114701314478, 0.4965333233564304]}, {"box":
    "blue_4", "place": [0.7347381314585725, 0.5822287250728688]}, {"box": "red_4", "place": [0.3988905542722779,
    0.303026836083567]}, {"box": "blue_2", "place": [0.6283693319956136, 0.5321753674101715]}, {"box":
    "red_3", "place": [0.31253722480094975, 0.35782832537325965]}, {"box": "red_1", "place": [0.23373326498180913,
    0.29263602018334245]}, {"box": "red_5", "place": [0.2713830688368273, 0.19754347048132473]}]', cost: 11.029571,
  lower_bound: 11.029571, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 2473 expansions)
    from the phase+hungarian+2opt plan, seconds: 6.7855}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.316, 0.471]
  red_2:
    color: red
    position: [0.697, 0.2]
  red_3:
    color: red
    position: [0.622, 0.487]
  red_4:
    color: red
    position: [0.962, 0.72]
  red_5:
    color: red
    position: [0.034, 0.318]
  blue_1:
    color: blue
    position: [0.807, 0.258]
  blue_2:
    color: blue
    position: [0.513, 0.768]
  blue_3:
    color: blue
    position: [0.956, 0.313]
  blue_4:
    color: blue
    position: [1.032, 0.746]
  blue_5:
    color: blue
    position: [1.114, 0.281]
bowls:
  bowl_1:
    center: [0.418, 0.38]
    radius: 0.047
  bowl_2:
    center: [0.602, 0.184]
    radius: 0.056
  bowl_3:
    center: [0.208, 0.754]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.318, 0.271]
  radius: 0.087
- type: circle
  color: blue
  center: [0.716, 0.484]
  radius: 0.1
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 13.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.817, 1.183]
