task: shape_formation
id: t7_07
tier: 7
seed: 7700008
reference: {answer: '[{"box": "green_4", "place": [0.6422, 0.15380000000000005]}, {"box": "yellow_2",
    "place": [0.816, 0.757]}, {"box": "red_3", "place": [0.2901878142353912, 0.35490932305712336]}, {"box":
    "blue_4", "place": [0.8741593547225913, 0.3228151278820811]}, {"box": "blue_6", "place": [0.9132563464030812,
    0.431584963711136]}, {"box": "green_2", "place": [0.5191333333333334, 0.06779999999999999]}, {"box":
    "blue_2", "place": [0.8314491046116617, 0.23385971725565036]}, {"box": "yellow_3", "place": [0.756,
    0.6676666666666666]}, {"box": "yellow_4", "place": [0.696, 0.5783333333333334]}, {"box": "green_3",
    "place": [0.4818, 0.13419999999999999]}, {"box": "yellow_1", "place": [0.636, 0.489]}, {"box": "blue_3",
    "place": [0.8141342763280784, 0.42350221635724217]}, {"box": "green_1", "place": [0.6048666666666667,
    0.2202]}, {"box": "green_5", "place": [0.4995333333333333, 0.22820000000000001]}, {"box": "blue_1",
    "place": [0.7564758916581554, 0.32182828712109757]}, {"box": "green_6", "place": [0.6244666666666667,
    0.05979999999999999]}, {"box": "red_2", "place": [0.23185526703120246, 0.248802813596]}, {"box": "red_4",
    "place": [0.11291623137559456, 0.27149164808934517]}, {"box": "red_5", "place": [0.09774041195548208,
    0.39162062843247675]}, {"box": "red_1", "place": [0.20730027540232965, 0.443175586825055]}, {"box":
    "blue_5", "place": [0.7003758433025526, 0.4030456560324766]}]', cost: 23.630139, lower_bound: 21.037748,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 3.9885}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.207, 0.548]
  red_2:
    color: red
    position: [0.293, 0.23]
  red_3:
    color: red
    position: [0.741, 0.624]
  red_4:
    color: red
    position: [0.055, 0.347]
  red_5:
    color: red
    position: [0.09, 0.514]
  blue_1:
    color: blue
    position: [0.392, 0.252]
  blue_2:
    color: blue
    position: [0.399, 0.076]
  blue_3:
    color: blue
    position: [0.526, 0.567]
  blue_4:
    color: blue
    position: [0.197, 0.123]
  blue_5:
    color: blue
    position: [0.334, 0.575]
  blue_6:
    color: blue
    position: [1.052, 0.534]
  green_1:
    color: green
    position: [1.16, 0.705]
  green_2:
    color: green
    position: [1.002, 0.52]
  green_3:
    color: green
    position: [0.678, 0.512]
  green_4:
    color: green
    position: [0.811, 0.248]
  green_5:
    color: green
    position: [0.525, 0.278]
  green_6:
    color: green
    position: [1.018, 0.05]
  yellow_1:
    color: yellow
    position: [0.066, 0.177]
  yellow_2:
    color: yellow
    position: [1.069, 0.185]
  yellow_3:
    color: yellow
    position: [0.961, 0.023]
  yellow_4:
    color: yellow
    position: [0.437, 0.572]
bowls:
  bowl_1:
    center: [0.609, 0.7]
    radius: 0.07
  bowl_2:
    center: [1.138, 0.629]
    radius: 0.046
  bowl_3:
    center: [0.436, 0.439]
    radius: 0.044
  bowl_4:
    center: [1.126, 0.34]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.188, 0.342]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.689, 0.401]
  - [0.839, 0.225]
  - [0.917, 0.442]
- type: polygon
  color: green
  vertices:
  - [0.635, 0.059]
  - [0.647, 0.217]
  - [0.489, 0.229]
  - [0.477, 0.071]
- type: line
  color: yellow
  start: [0.636, 0.489]
  end: [0.816, 0.757]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 28.4
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.81, 1.19]
