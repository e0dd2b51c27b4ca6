task: shape_formation
id: t5_13
tier: 5
seed: 7500014
reference: {answer: '[{"box": "red_4", "place": [0.7720081306187558, 0.3933837832075331]}, {"box": "red_3",
    "place": [0.8949918693812443, 0.433343622247828]}, {"box": "blue_3", "place": [0.6302, 0.21713333333333337]},
    {"box": "red_2", "place": [0.6960000000000001, 0.49799999999999994]}, {"box": "blue_1", "place": [0.5522,
    0.10846666666666667]}, {"box": "red_5", "place": [0.7720081306187558, 0.6026162167924669]}, {"box":
    "red_1", "place": [0.8949918693812443, 0.562656377752172]}, {"box": "green_1", "place": [0.361, 0.419]},
    {"box": "green_2", "place": [0.277, 0.5196666666666666]}, {"box": "green_4", "place": [0.19300000000000003,
    0.6203333333333333]}, {"box": "blue_2", "place": [0.4438, 0.3015333333333333]}, {"box": "blue_4",
    "place": [0.5402, 0.29819999999999997]}, {"box": "green_3", "place": [0.10899999999999999, 0.721]},
    {"box": "blue_6", "place": [0.36579999999999996, 0.19286666666666663]}, {"box": "blue_5", "place":
    [0.4558, 0.1118]}]', cost: 14.984465, lower_bound: 13.798625, bound_method: 'the larger of the least
    f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance to
    its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 0.5242}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.828, 0.692]
  red_2:
    color: red
    position: [0.537, 0.358]
  red_3:
    color: red
    position: [0.823, 0.405]
  red_4:
    color: red
    position: [0.496, 0.093]
  red_5:
    color: red
    position: [0.591, 0.259]
  blue_1:
    color: blue
    position: [0.734, 0.551]
  blue_2:
    color: blue
    position: [0.098, 0.724]
  blue_3:
    color: blue
    position: [0.918, 0.482]
  blue_4:
    color: blue
    position: [0.413, 0.484]
  blue_5:
    color: blue
    position: [0.064, 0.058]
  blue_6:
    color: blue
    position: [0.284, 0.339]
  green_1:
    color: green
    position: [1.177, 0.455]
  green_2:
    color: green
    position: [0.315, 0.482]
  green_3:
    color: green
    position: [0.46, 0.533]
  green_4:
    color: green
    position: [0.394, 0.536]
bowls:
  bowl_1:
    center: [0.849, 0.204]
    radius: 0.043
  bowl_2:
    center: [1.043, 0.552]
    radius: 0.063
  bowl_3:
    center: [0.171, 0.447]
    radius: 0.07
shapes:
- type: circle
  color: red
  center: [0.806, 0.498]
  radius: 0.11
- type: polygon
  color: blue
  vertices:
  - [0.358, 0.182]
  - [0.521, 0.065]
  - [0.638, 0.228]
  - [0.475, 0.345]
- type: line
  color: green
  start: [0.361, 0.419]
  end: [0.109, 0.721]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 18.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.847, 1.153]
