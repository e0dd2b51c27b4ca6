task: shape_formation
id: t5_10
tier: 5
seed: 7500011
reference: {answer: '[{"box": "green_3", "place": [0.618, 0.684]}, {"box": "red_5", "place": [1.0931720436380201,
    0.17415998952425193]}, {"box": "green_1", "place": [0.932, 0.758]}, {"box": "blue_5", "place": [0.4706666666666667,
    0.2356]}, {"box": "red_4", "place": [0.9124582941207517, 0.08912255387748773]}, {"box": "red_2", "place":
    [0.8969877985953943, 0.21158413578068008]}, {"box": "red_3", "place": [1.008675038031501, 0.2641401613265123]},
    {"box": "blue_3", "place": [0.41359999999999997, 0.126]}, {"box": "blue_2", "place": [0.35733333333333334,
    0.3116]}, {"box": "red_1", "place": [1.0337068256143325, 0.06599315949106792]}, {"box": "blue_1",
    "place": [0.3226666666666667, 0.08839999999999998]}, {"box": "blue_6", "place": [0.20933333333333334,
    0.1644]}, {"box": "blue_4", "place": [0.2664, 0.274]}, {"box": "green_4", "place": [0.7226666666666667,
    0.7086666666666667]}, {"box": "green_2", "place": [0.8273333333333334, 0.7333333333333334]}]', cost: 17.249206,
  lower_bound: 15.776526, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 0.3621}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.369, 0.353]
  red_2:
    color: red
    position: [0.765, 0.322]
  red_3:
    color: red
    position: [0.932, 0.343]
  red_4:
    color: red
    position: [0.377, 0.234]
  red_5:
    color: red
    position: [0.66, 0.741]
  blue_1:
    color: blue
    position: [1.065, 0.63]
  blue_2:
    color: blue
    position: [0.571, 0.569]
  blue_3:
    color: blue
    position: [0.965, 0.426]
  blue_4:
    color: blue
    position: [0.362, 0.476]
  blue_5:
    color: blue
    position: [0.985, 0.725]
  blue_6:
    color: blue
    position: [0.14, 0.154]
  green_1:
    color: green
    position: [1.059, 0.41]
  green_2:
    color: green
    position: [0.826, 0.767]
  green_3:
    color: green
    position: [0.502, 0.022]
  green_4:
    color: green
    position: [0.667, 0.637]
bowls:
  bowl_1:
    center: [0.672, 0.244]
    radius: 0.041
  bowl_2:
    center: [1.076, 0.511]
    radius: 0.048
  bowl_3:
    center: [0.273, 0.366]
    radius: 0.068
shapes:
- type: circle
  color: red
  center: [0.989, 0.161]
  radius: 0.105
- type: polygon
  color: blue
  vertices:
  - [0.198, 0.172]
  - [0.368, 0.058]
  - [0.482, 0.228]
  - [0.312, 0.342]
- type: line
  color: green
  start: [0.932, 0.758]
  end: [0.618, 0.684]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 20.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.814, 1.186]
