task: shape_formation
id: t5_05
tier: 5
seed: 7500006
reference: {answer: '[{"box": "red_1", "place": [0.6274974875006297, 0.5393559700497313]}, {"box": "blue_6",
    "place": [0.922, 0.512]}, {"box": "blue_1", "place": [1.128, 0.4733333333333334]}, {"box": "blue_4",
    "place": [1.146, 0.342]}, {"box": "blue_3", "place": [1.0146666666666666, 0.324]}, {"box": "red_2",
    "place": [0.7270025124993703, 0.6763128874540301]}, {"box": "red_5", "place": [0.6274974875006297,
    0.7086440299502687]}, {"box": "blue_5", "place": [1.0533333333333335, 0.53]}, {"box": "green_4", "place":
    [0.479, 0.342]}, {"box": "red_3", "place": [0.7270025124993703, 0.5716871125459698]}, {"box": "green_1",
    "place": [0.3676666666666667, 0.386]}, {"box": "green_3", "place": [0.14500000000000002, 0.474]},
    {"box": "red_4", "place": [0.5660000000000001, 0.624]}, {"box": "green_2", "place": [0.25633333333333336,
    0.43]}, {"box": "blue_2", "place": [0.94, 0.3806666666666667]}]', cost: 17.466772, lower_bound: 16.321752,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.5248}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.571, 0.144]
  red_2:
    color: red
    position: [0.866, 0.08]
  red_3:
    color: red
    position: [0.644, 0.174]
  red_4:
    color: red
    position: [0.031, 0.404]
  red_5:
    color: red
    position: [0.188, 0.585]
  blue_1:
    color: blue
    position: [0.694, 0.354]
  blue_2:
    color: blue
    position: [0.068, 0.192]
  blue_3:
    color: blue
    position: [0.96, 0.226]
  blue_4:
    color: blue
    position: [1.052, 0.277]
  blue_5:
    color: blue
    position: [0.376, 0.703]
  blue_6:
    color: blue
    position: [0.56, 0.443]
  green_1:
    color: green
    position: [0.677, 0.481]
  green_2:
    color: green
    position: [0.162, 0.397]
  green_3:
    color: green
    position: [0.069, 0.263]
  green_4:
    color: green
    position: [0.865, 0.513]
bowls:
  bowl_1:
    center: [0.969, 0.091]
    radius: 0.042
  bowl_2:
    center: [0.488, 0.065]
    radius: 0.055
  bowl_3:
    center: [0.794, 0.362]
    radius: 0.049
shapes:
- type: circle
  color: red
  center: [0.655, 0.624]
  radius: 0.089
- type: polygon
  color: blue
  vertices:
  - [0.949, 0.315]
  - [1.146, 0.342]
  - [1.119, 0.539]
  - [0.922, 0.512]
- type: line
  color: green
  start: [0.479, 0.342]
  end: [0.145, 0.474]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 21.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.821, 1.179]
