task: shape_formation
id: t4_19
tier: 4
seed: 7400020
reference: {answer: '[{"box": "red_5", "place": [0.8813442049298928, 0.11720916678660322]}, {"box": "blue_6",
    "place": [0.2705692479486731, 0.3899741791398226]}, {"box": "blue_2", "place": [0.17742744031793997,
    0.46809311457205033]}, {"box": "blue_3", "place": [0.270523711011206, 0.5137718935304443]}, {"box":
    "red_2", "place": [0.8312023597322263, 0.3124987601032136]}, {"box": "blue_4", "place": [0.37714018059962007,
    0.4522296034264003]}, {"box": "blue_1", "place": [0.3845930646373824, 0.555797444866404]}, {"box":
    "red_4", "place": [0.7853301849203651, 0.19663887196052537]}, {"box": "red_1", "place": [0.9555669429133611,
    0.30467440373423366]}, {"box": "red_3", "place": [0.9865563075041547, 0.18397879741542417]}, {"box":
    "blue_5", "place": [0.356184825710309, 0.3324847183446229]}]', cost: 13.118718, lower_bound: 12.673825,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3368}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.882, 0.78]
  red_2:
    color: red
    position: [0.519, 0.725]
  red_3:
    color: red
    position: [1.117, 0.578]
  red_4:
    color: red
    position: [0.342, 0.773]
  red_5:
    color: red
    position: [0.672, 0.195]
  blue_1:
    color: blue
    position: [0.554, 0.647]
  blue_2:
    color: blue
    position: [0.178, 0.65]
  blue_3:
    color: blue
    position: [0.256, 0.58]
  blue_4:
    color: blue
    position: [1.006, 0.566]
  blue_5:
    color: blue
    position: [1.059, 0.188]
  blue_6:
    color: blue
    position: [0.838, 0.266]
bowls:
  bowl_1:
    center: [0.87, 0.183]
    radius: 0.045
  bowl_2:
    center: [0.529, 0.106]
    radius: 0.061
  bowl_3:
    center: [0.657, 0.548]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.888, 0.223]
  radius: 0.106
- type: polygon
  color: blue
  vertices:
  - [0.396, 0.56]
  - [0.168, 0.476]
  - [0.354, 0.32]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 15.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.835, 1.165]
