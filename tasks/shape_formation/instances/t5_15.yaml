task: shape_formation
id: t5_15
tier: 5
seed: 7500016
reference: {answer: '[{"box": "green_3", "place": [0.053, 0.248]}, {"box": "red_1", "place": [0.5491484105331206,
    0.45421382405972466]}, {"box": "blue_3", "place": [0.6586, 0.2718]}, {"box": "blue_1", "place": [0.6818,
    0.16140000000000007]}, {"box": "blue_6", "place": [0.6394, 0.0822]}, {"box": "blue_4", "place": [0.49219999999999997,
    0.18060000000000004]}, {"box": "red_3", "place": [0.45635158946687926, 0.4240623091475023]}, {"box":
    "red_2", "place": [0.45635158946687937, 0.5819376908524978]}, {"box": "red_4", "place": [0.5491484105331206,
    0.5517861759402752]}, {"box": "green_1", "place": [0.1743333333333333, 0.428]}, {"box": "red_5", "place":
    [0.39899999999999997, 0.503]}, {"box": "green_2", "place": [0.235, 0.518]}, {"box": "blue_5", "place":
    [0.5346, 0.25980000000000003]}, {"box": "green_4", "place": [0.11366666666666667, 0.33799999999999997]},
    {"box": "blue_2", "place": [0.5154, 0.07020000000000001]}]', cost: 16.752076, lower_bound: 15.689966,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.8054}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.346, 0.244]
  red_2:
    color: red
    position: [0.313, 0.704]
  red_3:
    color: red
    position: [0.365, 0.308]
  red_4:
    color: red
    position: [0.294, 0.756]
  red_5:
    color: red
    position: [0.045, 0.631]
  blue_1:
    color: blue
    position: [0.769, 0.191]
  blue_2:
    color: blue
    position: [0.063, 0.513]
  blue_3:
    color: blue
    position: [0.686, 0.325]
  blue_4:
    color: blue
    position: [0.44, 0.264]
  blue_5:
    color: blue
    position: [0.091, 0.578]
  blue_6:
    color: blue
    position: [0.89, 0.18]
  green_1:
    color: green
    position: [0.9, 0.778]
  green_2:
    color: green
    position: [0.236, 0.527]
  green_3:
    color: green
    position: [0.793, 0.097]
  green_4:
    color: green
    position: [1.037, 0.396]
bowls:
  bowl_1:
    center: [0.803, 0.469]
    radius: 0.059
  bowl_2:
    center: [0.203, 0.634]
    radius: 0.063
  bowl_3:
    center: [0.65, 0.671]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.482, 0.503]
  radius: 0.083
- type: polygon
  color: blue
  vertices:
  - [0.503, 0.069]
  - [0.689, 0.087]
  - [0.671, 0.273]
  - [0.485, 0.255]
- type: line
  color: green
  start: [0.053, 0.248]
  end: [0.235, 0.518]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 20.2
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.808, 1.192]
