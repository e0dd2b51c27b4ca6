task: shape_formation
id: t6_16
tier: 6
seed: 7600017
reference: {answer: '[{"box": "blue_2", "place": [0.8042, 0.195]}, {"box": "blue_6", "place": [1.021,
    0.232]}, {"box": "red_5", "place": [0.502, 0.122]}, {"box": "blue_5", "place": [0.842, 0.298]}, {"box":
    "green_4", "place": [0.4628, 0.5896]}, {"box": "red_2", "place": [0.4919, 0.2179]}, {"box": "blue_4",
    "place": [0.9126, 0.2135]}, {"box": "green_6", "place": [0.5093, 0.4415]}, {"box": "red_4", "place":
    [0.3976, 0.2379]}, {"box": "red_1", "place": [0.3494, 0.1544]}, {"box": "red_3", "place": [0.414,
    0.0828]}, {"box": "green_2", "place": [0.4232, 0.4364]}, {"box": "green_1", "place": [0.356, 0.4811]},
    {"box": "green_3", "place": [0.3767, 0.5845]}, {"box": "blue_1", "place": [0.8801, 0.4009]}, {"box":
    "blue_3", "place": [0.9506, 0.3164]}, {"box": "green_5", "place": [0.53, 0.5449]}]', cost: 19.971906,
  lower_bound: 15.012243, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0503}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.182, 0.24]
  red_2:
    color: red
    position: [0.774, 0.555]
  red_3:
    color: red
    position: [0.041, 0.289]
  red_4:
    color: red
    position: [0.328, 0.522]
  red_5:
    color: red
    position: [1.166, 0.489]
  blue_1:
    color: blue
    position: [0.024, 0.553]
  blue_2:
    color: blue
    position: [0.39, 0.278]
  blue_3:
    color: blue
    position: [0.994, 0.762]
  blue_4:
    color: blue
    position: [0.512, 0.274]
  blue_5:
    color: blue
    position: [0.477, 0.419]
  blue_6:
    color: blue
    position: [1.08, 0.284]
  green_1:
    color: green
    position: [0.231, 0.503]
  green_2:
    color: green
    position: [0.33, 0.388]
  green_3:
    color: green
    position: [0.211, 0.661]
  green_4:
    color: green
    position: [1.028, 0.643]
  green_5:
    color: green
    position: [1.126, 0.549]
  green_6:
    color: green
    position: [1.007, 0.184]
bowls:
  bowl_1:
    center: [0.749, 0.335]
    radius: 0.06
  bowl_2:
    center: [1.132, 0.725]
    radius: 0.047
  bowl_3:
    center: [0.092, 0.505]
    radius: 0.046
  bowl_4:
    center: [0.611, 0.189]
    radius: 0.05
shapes:
- type: circle
  color: red
  center: [0.431, 0.163]
  radius: 0.082
- type: polygon
  color: blue
  vertices:
  - [1.021, 0.232]
  - [0.88, 0.401]
  - [0.804, 0.195]
- type: polygon
  color: green
  vertices:
  - [0.35, 0.451]
  - [0.505, 0.42]
  - [0.536, 0.575]
  - [0.381, 0.606]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
