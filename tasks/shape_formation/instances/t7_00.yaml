task: shape_formation
id: t7_00
tier: 7
seed: 7700002
reference: {answer: '[{"box": "blue_6", "place": [0.908, 0.192]}, {"box": "red_4", "place": [0.6712, 0.1845]},
    {"box": "green_6", "place": [0.7831, 0.4996]}, {"box": "green_3", "place": [0.866, 0.6721]}, {"box":
    "blue_4", "place": [0.9755, 0.359]}, {"box": "green_1", "place": [0.9027, 0.5421]}, {"box": "green_2",
    "place": [0.7769, 0.7084]}, {"box": "yellow_1", "place": [0.165, 0.443]}, {"box": "yellow_4", "place":
    [0.059, 0.513]}, {"box": "green_5", "place": [0.6573, 0.6659]}, {"box": "blue_5", "place": [0.879,
    0.398]}, {"box": "blue_2", "place": [1.072, 0.32]}, {"box": "red_1", "place": [0.7262, 0.2858]}, {"box":
    "red_3", "place": [0.6469, 0.3694]}, {"box": "red_2", "place": [0.5429, 0.3198]}, {"box": "red_5",
    "place": [0.5579, 0.2055]}, {"box": "yellow_3", "place": [0.271, 0.373]}, {"box": "blue_1", "place":
    [0.8935, 0.295]}, {"box": "yellow_2", "place": [0.377, 0.303]}, {"box": "green_4", "place": [0.694,
    0.5359]}, {"box": "blue_3", "place": [0.99, 0.256]}]', cost: 23.715276, lower_bound: 17.991759, bound_method: 'each
    box off its outline moved once (2 handling + distance to its outline band / v_max), plus home to the
    nearest box and the least start-to-outline gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt,
  seconds: 0.0455}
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
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
