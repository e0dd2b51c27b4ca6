task: shape_formation
id: t5_03
tier: 5
seed: 7500004
reference: {answer: '[{"box": "red_1", "place": [0.8416, 0.1566]}, {"box": "red_4", "place": [0.9567,
    0.1089]}, {"box": "red_5", "place": [1.0377, 0.2037]}, {"box": "blue_2", "place": [0.627, 0.3859]},
    {"box": "blue_3", "place": [0.4496, 0.4448]}, {"box": "green_4", "place": [0.393, 0.1957]}, {"box":
    "blue_4", "place": [0.395, 0.3341]}, {"box": "green_2", "place": [0.293, 0.267]}, {"box": "blue_1",
    "place": [0.4815, 0.2713]}, {"box": "blue_5", "place": [0.5405, 0.4487]}, {"box": "red_2", "place":
    [0.9726, 0.3099]}, {"box": "blue_6", "place": [0.5724, 0.2752]}, {"box": "green_1", "place": [0.493,
    0.1243]}, {"box": "red_3", "place": [0.8514, 0.2808]}, {"box": "green_3", "place": [0.593, 0.053]}]',
  cost: 15.129164, lower_bound: 11.496991, bound_method: 'each box off its outline moved once (2 handling
    + distance to its outline band / v_max), plus home to the nearest box and the least start-to-outline
    gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0214}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.874, 0.197]
  red_2:
    color: red
    position: [1.033, 0.736]
  red_3:
    color: red
    position: [0.601, 0.188]
  red_4:
    color: red
    position: [0.907, 0.124]
  red_5:
    color: red
    position: [1.046, 0.153]
  blue_1:
    color: blue
    position: [0.129, 0.113]
  blue_2:
    color: blue
    position: [1.017, 0.305]
  blue_3:
    color: blue
    position: [0.784, 0.558]
  blue_4:
    color: blue
    position: [0.268, 0.304]
  blue_5:
    color: blue
    position: [0.628, 0.457]
  blue_6:
    color: blue
    position: [1.065, 0.098]
  green_1:
    color: green
    position: [0.502, 0.375]
  green_2:
    color: green
    position: [0.405, 0.548]
  green_3:
    color: green
    position: [1.169, 0.623]
  green_4:
    color: green
    position: [0.49, 0.464]
bowls:
  bowl_1:
    center: [0.69, 0.25]
    radius: 0.063
  bowl_2:
    center: [0.91, 0.718]
    radius: 0.042
  bowl_3:
    center: [0.391, 0.675]
    radius: 0.055
shapes:
- type: circle
  color: red
  center: [0.932, 0.212]
  radius: 0.106
- type: polygon
  color: blue
  vertices:
  - [0.387, 0.318]
  - [0.553, 0.236]
  - [0.635, 0.402]
  - [0.469, 0.484]
- type: line
  color: green
  start: [0.293, 0.267]
  end: [0.593, 0.053]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
