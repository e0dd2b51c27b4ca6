task: shape_formation
id: t6_11
tier: 6
seed: 7600012
reference: {answer: '[{"box": "blue_5", "place": [0.1477, 0.4779]}, {"box": "red_2", "place": [1.0421,
    0.2136]}, {"box": "blue_6", "place": [0.3149, 0.5753]}, {"box": "blue_1", "place": [0.2258, 0.6338]},
    {"box": "green_6", "place": [0.776, 0.706]}, {"box": "red_4", "place": [0.988, 0.38]}, {"box": "green_3",
    "place": [0.956, 0.582]}, {"box": "red_1", "place": [1.0755, 0.3164]}, {"box": "green_2", "place":
    [0.8547, 0.5633]}, {"box": "red_5", "place": [0.9005, 0.3164]}, {"box": "blue_4", "place": [0.2428,
    0.526]}, {"box": "green_1", "place": [0.7947, 0.6047]}, {"box": "green_4", "place": [0.8773, 0.7247]},
    {"box": "green_5", "place": [0.9373, 0.6833]}, {"box": "blue_2", "place": [0.1472, 0.6716]}, {"box":
    "blue_3", "place": [0.1413, 0.5653]}, {"box": "red_3", "place": [0.9339, 0.2136]}]', cost: 17.905401,
  lower_bound: 14.576616, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0461}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.081, 0.603]
  red_2:
    color: red
    position: [0.207, 0.485]
  red_3:
    color: red
    position: [0.391, 0.276]
  red_4:
    color: red
    position: [0.836, 0.636]
  red_5:
    color: red
    position: [0.771, 0.455]
  blue_1:
    color: blue
    position: [0.381, 0.611]
  blue_2:
    color: blue
    position: [1.047, 0.736]
  blue_3:
    color: blue
    position: [0.158, 0.585]
  blue_4:
    color: blue
    position: [0.648, 0.321]
  blue_5:
    color: blue
    position: [0.67, 0.11]
  blue_6:
    color: blue
    position: [0.941, 0.337]
  green_1:
    color: green
    position: [0.168, 0.313]
  green_2:
    color: green
    position: [0.803, 0.279]
  green_3:
    color: green
    position: [0.971, 0.504]
  green_4:
    color: green
    position: [0.916, 0.766]
  green_5:
    color: green
    position: [0.964, 0.77]
  green_6:
    color: green
    position: [0.271, 0.569]
bowls:
  bowl_1:
    center: [0.525, 0.317]
    radius: 0.063
  bowl_2:
    center: [0.878, 0.073]
    radius: 0.052
  bowl_3:
    center: [0.146, 0.194]
    radius: 0.059
  bowl_4:
    center: [0.623, 0.704]
    radius: 0.052
shapes:
- type: circle
  color: red
  center: [0.988, 0.288]
  radius: 0.092
- type: polygon
  color: blue
  vertices:
  - [0.326, 0.568]
  - [0.148, 0.685]
  - [0.136, 0.472]
- type: polygon
  color: green
  vertices:
  - [0.776, 0.706]
  - [0.804, 0.554]
  - [0.956, 0.582]
  - [0.928, 0.734]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
