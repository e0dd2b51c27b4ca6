task: shape_formation
id: t7_11
tier: 7
seed: 7700012
reference: {answer: '[{"box": "green_3", "place": [0.7595999999999999, 0.1584]}, {"box": "green_2", "place":
    [0.7017333333333333, 0.3204]}, {"box": "blue_6", "place": [0.27466047979201885, 0.1446793597675505]},
    {"box": "yellow_4", "place": [0.8586666666666667, 0.6543333333333333]}, {"box": "blue_2", "place":
    [0.33823022998946833, 0.2326561121621906]}, {"box": "blue_4", "place": [0.21337221420553756, 0.2586265794452482]},
    {"box": "green_5", "place": [0.6610666666666667, 0.20640000000000003]}, {"box": "green_4", "place":
    [0.8442666666666666, 0.17959999999999998]}, {"box": "green_1", "place": [0.8849333333333333, 0.2936000000000001]},
    {"box": "red_2", "place": [0.6030976911642445, 0.4641854875277425]}, {"box": "red_5", "place": [0.5179531828539087,
    0.5346231506065037]}, {"box": "blue_5", "place": [0.14503113017849975, 0.14880583121003824]}, {"box":
    "blue_3", "place": [0.10500283001622726, 0.2698914392009125]}, {"box": "red_4", "place": [0.5586322812719743,
    0.6373668249971894]}, {"box": "green_6", "place": [0.7864, 0.34159999999999996]}, {"box": "yellow_1",
    "place": [0.9613333333333334, 0.6436666666666667]}, {"box": "red_1", "place": [0.6689178550363768,
    0.6304282448209242]}, {"box": "yellow_3", "place": [0.756, 0.665]}, {"box": "yellow_2", "place": [1.064,
    0.633]}, {"box": "red_3", "place": [0.6963989896734957, 0.5233962920476404]}, {"box": "blue_1", "place":
    [0.1896239003246663, 0.04963847683345057]}]', cost: 22.227137, lower_bound: 20.019851, bound_method: 'the
    larger of the least f-value left open by A* after 200000 expansions and: each box moved once (2 handling
    + distance to its outline / v_max), home to the nearest box, the least start-to-outline distance per
    later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.422}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.01, 0.727]
  red_2:
    color: red
    position: [1.155, 0.088]
  red_3:
    color: red
    position: [1.017, 0.635]
  red_4:
    color: red
    position: [0.074, 0.697]
  red_5:
    color: red
    position: [0.426, 0.493]
  blue_1:
    color: blue
    position: [0.42, 0.774]
  blue_2:
    color: blue
    position: [0.52, 0.609]
  blue_3:
    color: blue
    position: [0.065, 0.386]
  blue_4:
    color: blue
    position: [0.254, 0.382]
  blue_5:
    color: blue
    position: [0.255, 0.505]
  blue_6:
    color: blue
    position: [0.746, 0.368]
  green_1:
    color: green
    position: [1.004, 0.264]
  green_2:
    color: green
    position: [0.661, 0.375]
  green_3:
    color: green
    position: [0.457, 0.022]
  green_4:
    color: green
    position: [0.437, 0.429]
  green_5:
    color: green
    position: [0.329, 0.349]
  green_6:
    color: green
    position: [0.723, 0.664]
  yellow_1:
    color: yellow
    position: [0.649, 0.45]
  yellow_2:
    color: yellow
    position: [1.056, 0.757]
  yellow_3:
    color: yellow
    position: [0.655, 0.541]
  yellow_4:
    color: yellow
    position: [0.401, 0.308]
bowls:
  bowl_1:
    center: [0.97, 0.39]
    radius: 0.065
  bowl_2:
    center: [0.968, 0.134]
    radius: 0.054
  bowl_3:
    center: [0.445, 0.124]
    radius: 0.065
  bowl_4:
    center: [1.127, 0.185]
    radius: 0.056
shapes:
- type: circle
  color: red
  center: [0.609, 0.558]
  radius: 0.094
- type: polygon
  color: blue
  vertices:
  - [0.101, 0.282]
  - [0.181, 0.04]
  - [0.351, 0.23]
- type: polygon
  color: green
  vertices:
  - [0.889, 0.305]
  - [0.718, 0.366]
  - [0.657, 0.195]
  - [0.828, 0.134]
- type: line
  color: yellow
  start: [1.064, 0.633]
  end: [0.756, 0.665]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 26.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.806, 1.194]
