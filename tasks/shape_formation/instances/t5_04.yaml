task: shape_formation
id: t5_04
tier: 5
seed: 7500005
reference: {answer: '[{"box": "red_2", "place": [0.4021307061422684, 0.4418125840457824]}, {"box": "blue_5",
    "place": [0.1653333333333333, 0.539]}, {"box": "blue_6", "place": [0.052, 0.579]}, {"box": "green_1",
    "place": [0.862, 0.192]}, {"box": "red_5", "place": [0.5288417908928584, 0.44978456978021475]}, {"box":
    "green_3", "place": [0.9793333333333334, 0.36133333333333334]}, {"box": "green_4", "place": [1.038,
    0.446]}, {"box": "red_1", "place": [0.5604158604759312, 0.5727574516899453]}, {"box": "red_3", "place":
    [0.45321862389083417, 0.6407868866702533]}, {"box": "blue_3", "place": [0.2819999999999999, 0.689]},
    {"box": "blue_1", "place": [0.16866666666666663, 0.729]}, {"box": "blue_4", "place": [0.09199999999999997,
    0.6923333333333332]}, {"box": "red_4", "place": [0.35539301859810785, 0.5598585078138043]}, {"box":
    "green_2", "place": [0.9206666666666666, 0.27666666666666667]}, {"box": "blue_2", "place": [0.242,
    0.5756666666666667]}]', cost: 18.029564, lower_bound: 16.898716, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 0.4584}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.146, 0.386]
  red_2:
    color: red
    position: [0.597, 0.133]
  red_3:
    color: red
    position: [0.759, 0.707]
  red_4:
    color: red
    position: [0.398, 0.061]
  red_5:
    color: red
    position: [0.638, 0.323]
  blue_1:
    color: blue
    position: [0.723, 0.771]
  blue_2:
    color: blue
    position: [0.715, 0.34]
  blue_3:
    color: blue
    position: [0.916, 0.721]
  blue_4:
    color: blue
    position: [0.164, 0.643]
  blue_5:
    color: blue
    position: [0.485, 0.148]
  blue_6:
    color: blue
    position: [0.204, 0.352]
  green_1:
    color: green
    position: [0.063, 0.211]
  green_2:
    color: green
    position: [0.322, 0.356]
  green_3:
    color: green
    position: [0.804, 0.533]
  green_4:
    color: green
    position: [1.14, 0.472]
bowls:
  bowl_1:
    center: [0.351, 0.681]
    radius: 0.041
  bowl_2:
    center: [1.111, 0.244]
    radius: 0.047
  bowl_3:
    center: [0.595, 0.408]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.46, 0.533]
  radius: 0.108
- type: polygon
  color: blue
  vertices:
  - [0.222, 0.519]
  - [0.282, 0.689]
  - [0.112, 0.749]
  - [0.052, 0.579]
- type: line
  color: green
  start: [1.038, 0.446]
  end: [0.862, 0.192]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 21.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.805, 1.195]
