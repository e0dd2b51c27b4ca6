task: shape_formation
id: t4_05
tier: 4
seed: 7400006
reference: {answer: '[{"box": "red_2", "place": [0.3369074250747134, 0.5528194201788474]}, {"box": "blue_5",
    "place": [0.48078078421345605, 0.2722423719524103]}, {"box": "blue_1", "place": [0.39125208805328643,
    0.17194992908498272]}, {"box": "blue_4", "place": [0.2790019286850971, 0.1872530996724775]}, {"box":
    "red_3", "place": [0.14517310072600825, 0.5648823213963496]}, {"box": "blue_2", "place": [0.34904128387239336,
    0.29981634908063215]}, {"box": "blue_3", "place": [0.523750189823026, 0.16744999355318027]}, {"box":
    "red_1", "place": [0.23665815752753927, 0.48919930042874454]}, {"box": "red_4", "place": [0.3073798229646177,
    0.6678218375203546]}, {"box": "blue_6", "place": [0.41831498889507385, 0.38917834078842173]}, {"box":
    "red_5", "place": [0.18888149370712135, 0.6752771204757035]}]', cost: 14.594572, lower_bound: 13.844586,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.4028}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.008, 0.028]
  red_2:
    color: red
    position: [1.055, 0.199]
  red_3:
    color: red
    position: [0.039, 0.255]
  red_4:
    color: red
    position: [0.622, 0.483]
  red_5:
    color: red
    position: [0.713, 0.409]
  blue_1:
    color: blue
    position: [0.436, 0.315]
  blue_2:
    color: blue
    position: [0.061, 0.712]
  blue_3:
    color: blue
    position: [1.084, 0.54]
  blue_4:
    color: blue
    position: [0.144, 0.126]
  blue_5:
    color: blue
    position: [0.878, 0.617]
  blue_6:
    color: blue
    position: [0.465, 0.593]
bowls:
  bowl_1:
    center: [1.103, 0.313]
    radius: 0.042
  bowl_2:
    center: [0.65, 0.698]
    radius: 0.067
  bowl_3:
    center: [0.15, 0.25]
    radius: 0.043
shapes:
- type: circle
  color: red
  center: [0.243, 0.59]
  radius: 0.101
- type: polygon
  color: blue
  vertices:
  - [0.537, 0.167]
  - [0.412, 0.401]
  - [0.272, 0.176]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 17.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.842, 1.158]
