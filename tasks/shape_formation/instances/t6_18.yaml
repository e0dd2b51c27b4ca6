task: shape_formation
id: t6_18
tier: 6
seed: 7600019
reference: {answer: '[{"box": "red_3", "place": [0.40033968119990093, 0.18589935464532037]}, {"box": "blue_3",
    "place": [0.8405885938197838, 0.19775834699879824]}, {"box": "green_1", "place": [0.966, 0.46]}, {"box":
    "green_3", "place": [1.094, 0.588]}, {"box": "blue_1", "place": [1.0561621140571338, 0.26039585199600085]},
    {"box": "green_5", "place": [1.094, 0.46]}, {"box": "blue_5", "place": [0.9277832546284723, 0.30435437195600945]},
    {"box": "blue_6", "place": [0.8145542968474246, 0.3309337892035587]}, {"box": "green_6", "place":
    [0.902, 0.5240000000000001]}, {"box": "blue_2", "place": [0.9767844663666903, 0.17592992689400422]},
    {"box": "red_1", "place": [0.4473455202091017, 0.27140265838583727]}, {"box": "red_2", "place": [0.30449560392402275,
    0.20418259020791893]}, {"box": "green_4", "place": [1.0300000000000002, 0.652]}, {"box": "green_2",
    "place": [0.902, 0.652]}, {"box": "red_5", "place": [0.38055264911061515, 0.3425298418104812]}, {"box":
    "red_4", "place": [0.29226654555635934, 0.30098555495044244]}, {"box": "blue_4", "place": [0.8743227623296794,
    0.08696317899845338]}]', cost: 20.897238, lower_bound: 19.515195, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 2.7737}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.02, 0.071]
  red_2:
    color: red
    position: [0.31, 0.308]
  red_3:
    color: red
    position: [0.39, 0.034]
  red_4:
    color: red
    position: [0.124, 0.52]
  red_5:
    color: red
    position: [0.207, 0.731]
  blue_1:
    color: blue
    position: [1.122, 0.411]
  blue_2:
    color: blue
    position: [0.303, 0.719]
  blue_3:
    color: blue
    position: [0.515, 0.209]
  blue_4:
    color: blue
    position: [0.022, 0.195]
  blue_5:
    color: blue
    position: [0.524, 0.67]
  blue_6:
    color: blue
    position: [0.493, 0.584]
  green_1:
    color: green
    position: [0.687, 0.389]
  green_2:
    color: green
    position: [0.489, 0.759]
  green_3:
    color: green
    position: [0.953, 0.546]
  green_4:
    color: green
    position: [0.191, 0.476]
  green_5:
    color: green
    position: [1.089, 0.144]
  green_6:
    color: green
    position: [0.632, 0.48]
bowls:
  bowl_1:
    center: [0.216, 0.246]
    radius: 0.065
  bowl_2:
    center: [0.48, 0.455]
    radius: 0.048
  bowl_3:
    center: [0.541, 0.292]
    radius: 0.057
  bowl_4:
    center: [0.666, 0.688]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.365, 0.261]
  radius: 0.083
- type: polygon
  color: blue
  vertices:
  - [1.069, 0.256]
  - [0.812, 0.344]
  - [0.864, 0.078]
- type: polygon
  color: green
  vertices:
  - [0.902, 0.46]
  - [1.094, 0.46]
  - [1.094, 0.652]
  - [0.902, 0.652]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.1
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.808, 1.192]
