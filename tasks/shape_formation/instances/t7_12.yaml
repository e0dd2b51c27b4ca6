task: shape_formation
id: t7_12
tier: 7
seed: 7700013
reference: {answer: '[{"box": "red_5", "place": [0.7599535411788656, 0.42155168441977625]}, {"box": "red_3",
    "place": [0.8534881226167708, 0.4037090087502524]}, {"box": "blue_4", "place": [0.3764936085900753,
    0.36217159904826557]}, {"box": "green_5", "place": [0.22280000000000005, 0.5568000000000001]}, {"box":
    "green_2", "place": [0.13319999999999999, 0.6912]}, {"box": "blue_1", "place": [0.20066321567602347,
    0.3149459719697578]}, {"box": "green_6", "place": [0.07346666666666667, 0.6165333333333334]}, {"box":
    "green_4", "place": [0.14813333333333334, 0.5418666666666667]}, {"box": "blue_2", "place": [0.2565827983618249,
    0.4187966255291034]}, {"box": "red_4", "place": [0.748019158916447, 0.5160220476022389]}, {"box":
    "blue_5", "place": [0.3143416208616115, 0.46241674054578785]}, {"box": "yellow_4", "place": [0.6443333333333333,
    0.3486666666666666]}, {"box": "blue_6", "place": [0.3846356236551726, 0.2908012075815313]}, {"box":
    "blue_3", "place": [0.26675436917241463, 0.28680523285330217]}, {"box": "yellow_1", "place": [0.663,
    0.24]}, {"box": "green_3", "place": [0.2825333333333333, 0.6314666666666666]}, {"box": "yellow_3",
    "place": [0.607, 0.566]}, {"box": "red_1", "place": [0.8341778864814436, 0.5565652673090238]}, {"box":
    "red_2", "place": [0.8993612908064726, 0.4871519919187086]}, {"box": "yellow_2", "place": [0.6256666666666667,
    0.45733333333333326]}, {"box": "green_1", "place": [0.20786666666666664, 0.7061333333333333]}]', cost: 22.602781,
  lower_bound: 21.174974, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 2.6641}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.988, 0.723]
  red_2:
    color: red
    position: [1.041, 0.613]
  red_3:
    color: red
    position: [1.16, 0.435]
  red_4:
    color: red
    position: [0.378, 0.274]
  red_5:
    color: red
    position: [0.661, 0.161]
  blue_1:
    color: blue
    position: [0.065, 0.441]
  blue_2:
    color: blue
    position: [0.244, 0.515]
  blue_3:
    color: blue
    position: [0.408, 0.03]
  blue_4:
    color: blue
    position: [0.959, 0.294]
  blue_5:
    color: blue
    position: [0.857, 0.708]
  blue_6:
    color: blue
    position: [0.753, 0.291]
  green_1:
    color: green
    position: [0.637, 0.691]
  green_2:
    color: green
    position: [0.301, 0.504]
  green_3:
    color: green
    position: [0.897, 0.064]
  green_4:
    color: green
    position: [0.176, 0.403]
  green_5:
    color: green
    position: [0.362, 0.42]
  green_6:
    color: green
    position: [0.141, 0.168]
  yellow_1:
    color: yellow
    position: [0.456, 0.026]
  yellow_2:
    color: yellow
    position: [1.167, 0.568]
  yellow_3:
    color: yellow
    position: [0.631, 0.76]
  yellow_4:
    color: yellow
    position: [0.4, 0.159]
bowls:
  bowl_1:
    center: [0.95, 0.193]
    radius: 0.046
  bowl_2:
    center: [0.816, 0.47]
    radius: 0.042
  bowl_3:
    center: [0.197, 0.095]
    radius: 0.047
  bowl_4:
    center: [0.925, 0.579]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.819, 0.477]
  radius: 0.081
- type: polygon
  color: blue
  vertices:
  - [0.42, 0.292]
  - [0.296, 0.492]
  - [0.184, 0.284]
- type: polygon
  color: green
  vertices:
  - [0.29, 0.624]
  - [0.178, 0.736]
  - [0.066, 0.624]
  - [0.178, 0.512]
- type: line
  color: yellow
  start: [0.663, 0.24]
  end: [0.607, 0.566]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 27.2
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.803, 1.197]
