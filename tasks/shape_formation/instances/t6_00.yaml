task: shape_formation
id: t6_00
tier: 6
seed: 7600001
reference: {answer: '[{"box": "green_3", "place": [0.3956666666666666, 0.511]}, {"box": "blue_1", "place":
    [0.900749675040661, 0.48345009817920453]}, {"box": "red_4", "place": [0.6017307350876334, 0.2844243213929547]},
    {"box": "blue_2", "place": [1.0182464254472707, 0.44795107997125017]}, {"box": "green_6", "place":
    [0.431, 0.5803333333333334]}, {"box": "green_1", "place": [0.397, 0.685]}, {"box": "red_5", "place":
    [0.5394116437618912, 0.44182437883011616]}, {"box": "blue_3", "place": [1.1150551237546806, 0.4076048088870745]},
    {"box": "green_4", "place": [0.2923333333333334, 0.651]}, {"box": "red_2", "place": [0.4587960986595519,
    0.37513339995767203]}, {"box": "green_5", "place": [0.291, 0.47700000000000004]}, {"box": "red_3",
    "place": [0.4973114152468693, 0.2778548146303207]}, {"box": "green_2", "place": [0.257, 0.5816666666666667]},
    {"box": "blue_4", "place": [0.9142011848826443, 0.3794449430901427]}, {"box": "red_1", "place": [0.6277501072440544,
    0.3857630851889363]}, {"box": "blue_6", "place": [0.9422025014189159, 0.2599393243014124]}, {"box":
    "blue_5", "place": [1.0255568564467754, 0.3236064351008842]}]', cost: 19.998767, lower_bound: 18.875319,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.8646}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.914, 0.538]
  red_2:
    color: red
    position: [0.055, 0.552]
  red_3:
    color: red
    position: [0.194, 0.289]
  red_4:
    color: red
    position: [0.979, 0.542]
  red_5:
    color: red
    position: [0.305, 0.576]
  blue_1:
    color: blue
    position: [0.493, 0.546]
  blue_2:
    color: blue
    position: [0.745, 0.453]
  blue_3:
    color: blue
    position: [0.533, 0.401]
  blue_4:
    color: blue
    position: [0.036, 0.194]
  blue_5:
    color: blue
    position: [0.955, 0.109]
  blue_6:
    color: blue
    position: [0.115, 0.102]
  green_1:
    color: green
    position: [0.66, 0.678]
  green_2:
    color: green
    position: [0.149, 0.166]
  green_3:
    color: green
    position: [0.65, 0.053]
  green_4:
    color: green
    position: [0.987, 0.649]
  green_5:
    color: green
    position: [0.27, 0.253]
  green_6:
    color: green
    position: [1.073, 0.513]
bowls:
  bowl_1:
    center: [1.133, 0.299]
    radius: 0.052
  bowl_2:
    center: [0.056, 0.723]
    radius: 0.04
  bowl_3:
    center: [0.481, 0.694]
    radius: 0.054
  bowl_4:
    center: [0.506, 0.179]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.545, 0.353]
  radius: 0.089
- type: polygon
  color: blue
  vertices:
  - [0.889, 0.487]
  - [0.945, 0.248]
  - [1.124, 0.416]
- type: polygon
  color: green
  vertices:
  - [0.448, 0.528]
  - [0.397, 0.685]
  - [0.24, 0.634]
  - [0.291, 0.477]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 24.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.818, 1.182]
