task: shape_formation
id: t6_06
tier: 6
seed: 7600007
reference: {answer: '[{"box": "green_4", "place": [1.0518, 0.4711333333333333]}, {"box": "blue_6", "place":
    [0.811049871338635, 0.3693533803389867]}, {"box": "blue_1", "place": [0.7555184145730515, 0.4674089256187559]},
    {"box": "blue_5", "place": [0.6703435484735992, 0.32074958422900623]}, {"box": "green_2", "place":
    [0.8618, 0.5262]}, {"box": "red_1", "place": [0.39855630750415466, 0.12597879741542417]}, {"box":
    "green_6", "place": [0.9238000000000001, 0.41646666666666665]}, {"box": "blue_4", "place": [0.7830306454207977,
    0.3202487526870187]}, {"box": "red_2", "place": [0.29334420492989277, 0.05920916678660322]}, {"box":
    "green_3", "place": [1.0702, 0.5698]}, {"box": "red_3", "place": [0.3675669429133611, 0.24667440373423366]},
    {"box": "red_5", "place": [0.24320235973222631, 0.2544987601032136]}, {"box": "green_1", "place":
    [0.8801999999999999, 0.6248666666666667]}, {"box": "blue_2", "place": [0.6993100324539987, 0.4669250555134189]},
    {"box": "red_4", "place": [0.19733018492036508, 0.13863887196052538]}, {"box": "blue_3", "place":
    [0.6424366774846662, 0.36964168517113954]}, {"box": "green_5", "place": [1.0082, 0.6795333333333334]}]',
  cost: 21.094477, lower_bound: 20.026696, bound_method: 'the larger of the least f-value left open by
    A* after 200000 expansions and: each box moved once (2 handling + distance to its outline / v_max),
    home to the nearest box, the least start-to-outline distance per later empty leg', proven: false,
  solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan, seconds: 0.9446}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.923, 0.672]
  red_2:
    color: red
    position: [0.939, 0.095]
  red_3:
    color: red
    position: [0.838, 0.746]
  red_4:
    color: red
    position: [0.331, 0.714]
  red_5:
    color: red
    position: [0.372, 0.608]
  blue_1:
    color: blue
    position: [0.772, 0.413]
  blue_2:
    color: blue
    position: [0.504, 0.675]
  blue_3:
    color: blue
    position: [0.236, 0.626]
  blue_4:
    color: blue
    position: [1.13, 0.108]
  blue_5:
    color: blue
    position: [0.731, 0.367]
  blue_6:
    color: blue
    position: [0.941, 0.321]
  green_1:
    color: green
    position: [0.185, 0.613]
  green_2:
    color: green
    position: [0.468, 0.218]
  green_3:
    color: green
    position: [0.477, 0.145]
  green_4:
    color: green
    position: [0.71, 0.124]
  green_5:
    color: green
    position: [0.419, 0.645]
  green_6:
    color: green
    position: [0.443, 0.072]
bowls:
  bowl_1:
    center: [1.13, 0.27]
    radius: 0.062
  bowl_2:
    center: [0.305, 0.313]
    radius: 0.051
  bowl_3:
    center: [0.228, 0.474]
    radius: 0.068
  bowl_4:
    center: [0.751, 0.635]
    radius: 0.07
shapes:
- type: circle
  color: red
  center: [0.3, 0.165]
  radius: 0.106
- type: polygon
  color: blue
  vertices:
  - [0.614, 0.321]
  - [0.839, 0.32]
  - [0.728, 0.516]
- type: polygon
  color: green
  vertices:
  - [1.021, 0.685]
  - [0.829, 0.603]
  - [0.911, 0.411]
  - [1.103, 0.493]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.4
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.822, 1.178]
