task: shape_formation
id: t7_01
tier: 7
seed: 7700002
reference: {answer: '[{"box": "blue_6", "place": [0.9162015783526034, 0.1984012318849587]}, {"box": "yellow_2",
    "place": [0.377, 0.303]}, {"box": "red_2", "place": [0.5431219453557014, 0.32021186006196817]}, {"box":
    "blue_3", "place": [0.9982173618786366, 0.26241355073454564]}, {"box": "green_1", "place": [0.8866666666666667,
    0.599]}, {"box": "blue_4", "place": [0.9658573893947667, 0.3628970136124777]}, {"box": "red_4", "place":
    [0.670726370573377, 0.18432694885833006]}, {"box": "yellow_3", "place": [0.271, 0.373]}, {"box": "yellow_4",
    "place": [0.059, 0.513]}, {"box": "green_5", "place": [0.7200000000000001, 0.6923333333333334]}, {"box":
    "blue_5", "place": [0.8804437420577579, 0.38774445296902993]}, {"box": "red_3", "place": [0.647363368829401,
    0.3692641505714115]}, {"box": "blue_1", "place": [0.8949470357115695, 0.2847210566695405]}, {"box":
    "red_1", "place": [0.7262272407288188, 0.2852826568893018]}, {"box": "red_5", "place": [0.5575610745127016,
    0.20591438361898856]}, {"box": "green_4", "place": [0.6733333333333333, 0.609]}, {"box": "yellow_1",
    "place": [0.16499999999999998, 0.443]}, {"box": "green_6", "place": [0.71, 0.479]}, {"box": "green_3",
    "place": [0.84, 0.5156666666666667]}, {"box": "green_2", "place": [0.85, 0.729]}, {"box": "blue_2",
    "place": [1.0623169205762526, 0.32391336888628136]}]', cost: 24.407638, lower_bound: 22.037619, bound_method: 'the
    larger of the least f-value left open by A* after 200000 expansions and: each box moved once (2 handling
    + distance to its outline / v_max), home to the nearest box, the least start-to-outline distance per
    later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 3.3589}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.066, 0.199]
  red_2:
    color: red
    position: [0.321, 0.434]
  red_3:
    color: red
    position: [0.633, 0.459]
  red_4:
    color: red
    position: [1.063, 0.033]
  red_5:
    color: red
    position: [0.229, 0.231]
  blue_1:
    color: blue
    position: [0.267, 0.635]
  blue_2:
    color: blue
    position: [1.091, 0.742]
  blue_3:
    color: blue
    position: [0.502, 0.596]
  blue_4:
    color: blue
    position: [0.775, 0.741]
  blue_5:
    color: blue
    position: [0.57, 0.656]
  blue_6:
    color: blue
    position: [0.702, 0.031]
  green_1:
    color: green
    position: [1.033, 0.444]
  green_2:
    color: green
    position: [0.72, 0.606]
  green_3:
    color: green
    position: [0.734, 0.544]
  green_4:
    color: green
    position: [0.054, 0.179]
  green_5:
    color: green
    position: [0.094, 0.73]
  green_6:
    color: green
    position: [0.17, 0.176]
  yellow_1:
    color: yellow
    position: [0.65, 0.707]
  yellow_2:
    color: yellow
    position: [0.9, 0.592]
  yellow_3:
    color: yellow
    position: [0.207, 0.076]
  yellow_4:
    color: yellow
    position: [0.308, 0.558]
bowls:
  bowl_1:
    center: [0.113, 0.064]
    radius: 0.055
  bowl_2:
    center: [0.472, 0.453]
    radius: 0.059
  bowl_3:
    center: [0.993, 0.647]
    radius: 0.065
  bowl_4:
    center: [0.364, 0.681]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.629, 0.273]
  radius: 0.098
- type: polygon
  color: blue
  vertices:
  - [0.908, 0.192]
  - [1.072, 0.32]
  - [0.879, 0.398]
- type: polygon
  color: green
  vertices:
  - [0.655, 0.674]
  - [0.71, 0.479]
  - [0.905, 0.534]
  - [0.85, 0.729]
- type: line
  color: yellow
  start: [0.059, 0.513]
  end: [0.377, 0.303]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 29.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.807, 1.193]
