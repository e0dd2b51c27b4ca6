task: shape_formation
id: t6_09
tier: 6
seed: 7600010
reference: {answer: '[{"box": "green_3", "place": [0.964, 0.07]}, {"box": "blue_2", "place": [0.909407407025891,
    0.4511654032470232]}, {"box": "blue_6", "place": [1.0563842656243538, 0.5324038554357268]}, {"box":
    "green_4", "place": [1.038, 0.238]}, {"box": "red_2", "place": [0.31853257648848066, 0.540203246971888]},
    {"box": "green_5", "place": [0.874, 0.22999999999999998]}, {"box": "green_2", "place": [1.042, 0.15599999999999997]},
    {"box": "blue_3", "place": [1.0977055232955273, 0.4562393243814429]}, {"box": "blue_1", "place": [0.9962815636663024,
    0.4487449431280519]}, {"box": "red_4", "place": [0.4207669780464899, 0.6050831710734781]}, {"box":
    "red_3", "place": [0.39065467094411505, 0.7223628640059063]}, {"box": "blue_4", "place": [0.9534814772848007,
    0.5428194357172561]}, {"box": "blue_5", "place": [0.998937740180211, 0.6163257360845614]}, {"box":
    "red_1", "place": [0.26980984011716336, 0.7299657763267076]}, {"box": "green_1", "place": [0.952,
    0.316]}, {"box": "red_5", "place": [0.225235934403751, 0.6173849416220201]}, {"box": "green_6", "place":
    [0.878, 0.14800000000000002]}]', cost: 20.657941, lower_bound: 18.626086, bound_method: 'the larger
    of the least f-value left open by A* after 200000 expansions and: each box moved once (2 handling
    + distance to its outline / v_max), home to the nearest box, the least start-to-outline distance per
    later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 1.2975}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.998, 0.548]
  red_2:
    color: red
    position: [0.823, 0.32]
  red_3:
    color: red
    position: [0.527, 0.717]
  red_4:
    color: red
    position: [0.671, 0.505]
  red_5:
    color: red
    position: [0.349, 0.198]
  blue_1:
    color: blue
    position: [0.949, 0.404]
  blue_2:
    color: blue
    position: [0.605, 0.15]
  blue_3:
    color: blue
    position: [1.091, 0.309]
  blue_4:
    color: blue
    position: [0.272, 0.589]
  blue_5:
    color: blue
    position: [0.581, 0.769]
  blue_6:
    color: blue
    position: [0.778, 0.57]
  green_1:
    color: green
    position: [0.109, 0.751]
  green_2:
    color: green
    position: [0.832, 0.191]
  green_3:
    color: green
    position: [0.315, 0.073]
  green_4:
    color: green
    position: [1.153, 0.626]
  green_5:
    color: green
    position: [0.157, 0.627]
  green_6:
    color: green
    position: [0.022, 0.337]
bowls:
  bowl_1:
    center: [0.686, 0.618]
    radius: 0.06
  bowl_2:
    center: [0.767, 0.085]
    radius: 0.059
  bowl_3:
    center: [0.51, 0.254]
    radius: 0.044
  bowl_4:
    center: [0.477, 0.456]
    radius: 0.068
shapes:
- type: circle
  color: red
  center: [0.325, 0.643]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.905, 0.442]
  - [1.108, 0.457]
  - [0.993, 0.625]
- type: polygon
  color: green
  vertices:
  - [1.081, 0.199]
  - [0.952, 0.316]
  - [0.835, 0.187]
  - [0.964, 0.07]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 24.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.803, 1.197]
