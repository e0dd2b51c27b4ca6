task: shape_formation
id: t6_16
tier: 6
seed: 7600017
reference: {answer: '[{"box": "blue_4", "place": [0.9234381003266854, 0.2153650217146883]}, {"box": "blue_6",
    "place": [1.0139551974133811, 0.24044377047616006]}, {"box": "red_5", "place": [0.5072416718428366,
    0.1328137866798564]}, {"box": "blue_5", "place": [0.838187464790297, 0.28766602298422606]}, {"box":
    "blue_3", "place": [0.9435071715471938, 0.3248814752377606]}, {"box": "green_5", "place": [0.5298,
    0.5439999999999999]}, {"box": "red_2", "place": [0.48326876715939254, 0.22618208590761474]}, {"box":
    "blue_2", "place": [0.815035989578558, 0.19688171250878642]}, {"box": "green_6", "place": [0.5091333333333333,
    0.4406666666666666]}, {"box": "red_4", "place": [0.38706220281172227, 0.23223488989116525]}, {"box":
    "red_1", "place": [0.35157618078745223, 0.1426074292524819]}, {"box": "red_3", "place": [0.4258511773985963,
    0.08116180826888174]}, {"box": "green_2", "place": [0.42233333333333334, 0.43653333333333333]}, {"box":
    "green_1", "place": [0.35619999999999996, 0.482]}, {"box": "green_3", "place": [0.3768666666666667,
    0.5853333333333334]}, {"box": "blue_1", "place": [0.8762499171081957, 0.39083530163537256]}, {"box":
    "green_4", "place": [0.46366666666666667, 0.5894666666666666]}]', cost: 19.892536, lower_bound: 18.39497,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.7757}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.182, 0.24]
  red_2:
    color: red
    position: [0.774, 0.555]
  red_3:
    color: red
    position: [0.041, 0.289]
  red_4:
    color: red
    position: [0.328, 0.522]
  red_5:
    color: red
    position: [1.166, 0.489]
  blue_1:
    color: blue
    position: [0.024, 0.553]
  blue_2:
    color: blue
    position: [0.39, 0.278]
  blue_3:
    color: blue
    position: [0.994, 0.762]
  blue_4:
    color: blue
    position: [0.512, 0.274]
  blue_5:
    color: blue
    position: [0.477, 0.419]
  blue_6:
    color: blue
    position: [1.08, 0.284]
  green_1:
    color: green
    position: [0.231, 0.503]
  green_2:
    color: green
    position: [0.33, 0.388]
  green_3:
    color: green
    position: [0.211, 0.661]
  green_4:
    color: green
    position: [1.028, 0.643]
  green_5:
    color: green
    position: [1.126, 0.549]
  green_6:
    color: green
    position: [1.007, 0.184]
bowls:
  bowl_1:
    center: [0.749, 0.335]
    radius: 0.06
  bowl_2:
    center: [1.132, 0.725]
    radius: 0.047
  bowl_3:
    center: [0.092, 0.505]
    radius: 0.046
  bowl_4:
    center: [0.611, 0.189]
    radius: 0.05
shapes:
- type: circle
  color: red
  center: [0.431, 0.163]
  radius: 0.082
- type: polygon
  color: blue
  vertices:
  - [1.021, 0.232]
  - [0.88, 0.401]
  - [0.804, 0.195]
- type: polygon
  color: green
  vertices:
  - [0.35, 0.451]
  - [0.505, 0.42]
  - [0.536, 0.575]
  - [0.381, 0.606]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 23.9
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.805, 1.195]
