task: shape_formation
id: t7_06
tier: 7
seed: 7700007
reference: {answer: '[{"box": "yellow_1", "place": [0.315, 0.16099999999999998]}, {"box": "green_6", "place":
    [0.7808, 0.41179999999999994]}, {"box": "green_4", "place": [0.7461333333333333, 0.49153333333333327]},
    {"box": "red_2", "place": [0.22261384357105812, 0.4383350015684967]}, {"box": "yellow_3", "place":
    [0.467, 0.435]}, {"box": "red_5", "place": [0.13647694902238727, 0.2816525720427033]}, {"box": "blue_2",
    "place": [0.2726024391580402, 0.5535999158911021]}, {"box": "yellow_2", "place": [0.3656666666666667,
    0.2523333333333333]}, {"box": "green_1", "place": [0.9092, 0.5442]}, {"box": "blue_1", "place": [0.43302449036155133,
    0.658797976842954]}, {"box": "blue_6", "place": [0.37782038695857606, 0.7411025709824348]}, {"box":
    "blue_4", "place": [0.48752684835308485, 0.5562935420882349]}, {"box": "red_4", "place": [0.24502325340711673,
    0.2609462570681941]}, {"box": "blue_5", "place": [0.3886268307384423, 0.5495990748021228]}, {"box":
    "green_3", "place": [0.8114666666666666, 0.5928666666666667]}, {"box": "red_1", "place": [0.2982587819235609,
    0.3577813239550446]}, {"box": "yellow_4", "place": [0.41633333333333333, 0.3436666666666667]}, {"box":
    "green_5", "place": [0.8785333333333333, 0.3631333333333333]}, {"box": "green_2", "place": [0.9438666666666666,
    0.4644666666666667]}, {"box": "blue_3", "place": [0.3163359727698518, 0.6426275336232586]}, {"box":
    "red_3", "place": [0.12262717207587681, 0.3912848453655612]}]', cost: 23.844002, lower_bound: 21.487585,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 3.0962}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.173, 0.664]
  red_2:
    color: red
    position: [0.667, 0.544]
  red_3:
    color: red
    position: [0.326, 0.696]
  red_4:
    color: red
    position: [0.743, 0.288]
  red_5:
    color: red
    position: [0.702, 0.362]
  blue_1:
    color: blue
    position: [1.128, 0.657]
  blue_2:
    color: blue
    position: [0.059, 0.229]
  blue_3:
    color: blue
    position: [1.11, 0.119]
  blue_4:
    color: blue
    position: [0.595, 0.48]
  blue_5:
    color: blue
    position: [0.704, 0.069]
  blue_6:
    color: blue
    position: [0.49, 0.767]
  green_1:
    color: green
    position: [0.473, 0.216]
  green_2:
    color: green
    position: [1.092, 0.044]
  green_3:
    color: green
    position: [0.558, 0.63]
  green_4:
    color: green
    position: [0.702, 0.447]
  green_5:
    color: green
    position: [0.73, 0.142]
  green_6:
    color: green
    position: [0.515, 0.073]
  yellow_1:
    color: yellow
    position: [0.841, 0.082]
  yellow_2:
    color: yellow
    position: [0.271, 0.417]
  yellow_3:
    color: yellow
    position: [0.381, 0.428]
  yellow_4:
    color: yellow
    position: [0.404, 0.356]
bowls:
  bowl_1:
    center: [0.824, 0.683]
    radius: 0.05
  bowl_2:
    center: [1.126, 0.494]
    radius: 0.066
  bowl_3:
    center: [0.976, 0.257]
    radius: 0.058
  bowl_4:
    center: [0.161, 0.094]
    radius: 0.055
shapes:
- type: circle
  color: red
  center: [0.205, 0.346]
  radius: 0.094
- type: polygon
  color: blue
  vertices:
  - [0.261, 0.554]
  - [0.493, 0.546]
  - [0.384, 0.751]
- type: polygon
  color: green
  vertices:
  - [0.872, 0.353]
  - [0.97, 0.505]
  - [0.818, 0.603]
  - [0.72, 0.451]
- type: line
  color: yellow
  start: [0.467, 0.435]
  end: [0.315, 0.161]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 28.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.808, 1.192]
