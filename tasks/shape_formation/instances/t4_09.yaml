task: shape_formation
id: t4_09
tier: 4
seed: 7400010
reference: {answer: '[{"box": "blue_6", "place": [0.8535488425168557, 0.2532480708614263]}, {"box": "blue_4",
    "place": [0.909037267685413, 0.3457287794756884]}, {"box": "red_2", "place": [0.8552193554301333,
    0.5124079901228661]}, {"box": "red_1", "place": [0.7755507501439868, 0.5972464378221402]}, {"box":
    "blue_3", "place": [0.9642369735308675, 0.41962332358282767]}, {"box": "red_4", "place": [0.6702456386756575,
    0.5476936137360698]}, {"box": "blue_1", "place": [0.9450557407288678, 0.24265200360098793]}, {"box":
    "red_5", "place": [0.7991521498649421, 0.410422121805864]}, {"box": "red_3", "place": [0.6848321058852802,
    0.4322298365130598]}, {"box": "blue_5", "place": [1.0168261096911335, 0.325463727410161]}, {"box":
    "blue_2", "place": [1.052895452649832, 0.24115422982430787]}]', cost: 11.865703, lower_bound: 10.923093,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.2427}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.928, 0.603]
  red_2:
    color: red
    position: [0.827, 0.46]
  red_3:
    color: red
    position: [0.607, 0.281]
  red_4:
    color: red
    position: [0.789, 0.376]
  red_5:
    color: red
    position: [0.928, 0.305]
  blue_1:
    color: blue
    position: [0.093, 0.308]
  blue_2:
    color: blue
    position: [1.164, 0.26]
  blue_3:
    color: blue
    position: [0.854, 0.559]
  blue_4:
    color: blue
    position: [0.64, 0.341]
  blue_5:
    color: blue
    position: [0.166, 0.674]
  blue_6:
    color: blue
    position: [0.368, 0.297]
bowls:
  bowl_1:
    center: [0.953, 0.535]
    radius: 0.041
  bowl_2:
    center: [0.099, 0.603]
    radius: 0.049
  bowl_3:
    center: [1.137, 0.459]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.757, 0.5]
  radius: 0.099
- type: polygon
  color: blue
  vertices:
  - [0.848, 0.244]
  - [1.064, 0.241]
  - [0.959, 0.429]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 14.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.814, 1.186]
