task: shape_formation
id: t5_14
tier: 5
seed: 7500015
reference: {answer: '[{"box": "blue_3", "place": [0.3863333333333332, 0.2773333333333333]}, {"box": "green_4",
    "place": [0.668, 0.588]}, {"box": "green_3", "place": [0.55, 0.582]}, {"box": "red_5", "place": [0.7895263760167432,
    0.2760792178166672]}, {"box": "blue_1", "place": [0.501, 0.256]}, {"box": "red_4", "place": [0.8287883868790669,
    0.12316378154045345]}, {"box": "red_1", "place": [0.9111714483287248, 0.17544566212717166]}, {"box":
    "green_2", "place": [0.786, 0.594]}, {"box": "red_3", "place": [0.8869061911491413, 0.2699525991503905]},
    {"box": "blue_6", "place": [0.5223333333333333, 0.3706666666666666]}, {"box": "red_2", "place": [0.7536075976263236,
    0.18535873936531713]}, {"box": "green_1", "place": [0.904, 0.6]}, {"box": "blue_2", "place": [0.4756666666666667,
    0.43866666666666665]}, {"box": "blue_4", "place": [0.36100000000000004, 0.46]}, {"box": "blue_5",
    "place": [0.3396666666666667, 0.3453333333333334]}]', cost: 16.463388, lower_bound: 15.621126, bound_method: 'the
    larger of the least f-value left open by A* after 200000 expansions and: each box moved once (2 handling
    + distance to its outline / v_max), home to the nearest box, the least start-to-outline distance per
    later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.507}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.977, 0.227]
  red_2:
    color: red
    position: [0.169, 0.573]
  red_3:
    color: red
    position: [0.773, 0.756]
  red_4:
    color: red
    position: [0.267, 0.043]
  red_5:
    color: red
    position: [0.557, 0.434]
  blue_1:
    color: blue
    position: [0.736, 0.348]
  blue_2:
    color: blue
    position: [0.946, 0.749]
  blue_3:
    color: blue
    position: [0.558, 0.028]
  blue_4:
    color: blue
    position: [0.213, 0.771]
  blue_5:
    color: blue
    position: [0.069, 0.498]
  blue_6:
    color: blue
    position: [0.979, 0.591]
  green_1:
    color: green
    position: [1.073, 0.322]
  green_2:
    color: green
    position: [0.972, 0.182]
  green_3:
    color: green
    position: [0.509, 0.641]
  green_4:
    color: green
    position: [0.302, 0.281]
bowls:
  bowl_1:
    center: [0.899, 0.412]
    radius: 0.046
  bowl_2:
    center: [1.04, 0.058]
    radius: 0.042
  bowl_3:
    center: [0.318, 0.681]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.834, 0.206]
  radius: 0.083
- type: polygon
  color: blue
  vertices:
  - [0.533, 0.428]
  - [0.361, 0.46]
  - [0.329, 0.288]
  - [0.501, 0.256]
- type: line
  color: green
  start: [0.55, 0.582]
  end: [0.904, 0.6]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 19.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.808, 1.192]
