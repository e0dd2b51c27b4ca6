task: shape_formation
id: t6_11
tier: 6
seed: 7600012
reference: {answer: '[{"box": "blue_5", "place": [0.136610434529704, 0.48283521290224607]}, {"box": "red_2",
    "place": [1.0466430070568795, 0.21711278166462739]}, {"box": "blue_6", "place": [0.3164911333735433,
    0.5631955200203166]}, {"box": "blue_1", "place": [0.2458756160851891, 0.6206660276293982]}, {"box":
    "green_6", "place": [0.7778666666666667, 0.6958666666666666]}, {"box": "red_4", "place": [0.9822232722033032,
    0.37981845901540096]}, {"box": "green_3", "place": [0.9541333333333333, 0.5921333333333334]}, {"box":
    "red_1", "place": [1.073539436701719, 0.32186745884699036]}, {"box": "green_2", "place": [0.8648000000000001,
    0.5652]}, {"box": "red_5", "place": [0.898890349176166, 0.3108794696191666]}, {"box": "blue_4", "place":
    [0.22140246710897638, 0.5151507202234827]}, {"box": "green_1", "place": [0.7965333333333334, 0.5945333333333334]},
    {"box": "green_4", "place": [0.8672000000000001, 0.7228]}, {"box": "green_5", "place": [0.9354666666666667,
    0.6934666666666668]}, {"box": "blue_2", "place": [0.15684852284651032, 0.6791838361065073]}, {"box":
    "blue_3", "place": [0.14260302298870653, 0.5892036580495409]}, {"box": "red_3", "place": [0.9387039348619323,
    0.21032183085381462]}]', cost: 17.912129, lower_bound: 16.884074, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 2.2455}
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
t_max: 21.5
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.805, 1.195]
