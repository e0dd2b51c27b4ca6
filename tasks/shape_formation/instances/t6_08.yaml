task: shape_formation
id: t6_08
tier: 6
seed: 7600009
reference: {answer: '[{"box": "blue_2", "place": [0.2040812974432503, 0.35570525772024575]}, {"box": "green_6",
    "place": [0.6710666666666667, 0.35433333333333333]}, {"box": "blue_1", "place": [0.1706852096592057,
    0.5515607488850415]}, {"box": "green_3", "place": [0.648, 0.4526]}, {"box": "green_5", "place": [0.6842666666666667,
    0.5243333333333333]}, {"box": "red_3", "place": [0.8735610745127016, 0.26808561638101147]}, {"box":
    "red_5", "place": [0.9633633688294009, 0.10473584942858852]}, {"box": "blue_6", "place": [0.2555494320075258,
    0.46413812374401064]}, {"box": "blue_4", "place": [0.2903354426138787, 0.5610726920906431]}, {"box":
    "red_2", "place": [0.9867263705733771, 0.28967305114166997]}, {"box": "green_2", "place": [0.818,
    0.4394000000000001]}, {"box": "green_4", "place": [0.7949333333333334, 0.5376666666666667]}, {"box":
    "red_1", "place": [1.0422272407288187, 0.18871734311069815]}, {"box": "green_1", "place": [0.7817333333333334,
    0.36766666666666664]}, {"box": "blue_5", "place": [0.13775242220531503, 0.43416926767167374]}, {"box":
    "blue_3", "place": [0.06979567474593773, 0.5331062970610613]}, {"box": "red_4", "place": [0.8591219453557013,
    0.15378813993803198]}]', cost: 18.568172, lower_bound: 17.091079, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 1.1311}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.032, 0.539]
  red_2:
    color: red
    position: [0.501, 0.764]
  red_3:
    color: red
    position: [0.608, 0.638]
  red_4:
    color: red
    position: [0.419, 0.613]
  red_5:
    color: red
    position: [0.89, 0.222]
  blue_1:
    color: blue
    position: [0.508, 0.313]
  blue_2:
    color: blue
    position: [0.791, 0.03]
  blue_3:
    color: blue
    position: [0.091, 0.537]
  blue_4:
    color: blue
    position: [0.341, 0.479]
  blue_5:
    color: blue
    position: [0.157, 0.072]
  blue_6:
    color: blue
    position: [0.88, 0.051]
  green_1:
    color: green
    position: [0.986, 0.457]
  green_2:
    color: green
    position: [1.037, 0.486]
  green_3:
    color: green
    position: [0.257, 0.566]
  green_4:
    color: green
    position: [1.035, 0.713]
  green_5:
    color: green
    position: [0.543, 0.589]
  green_6:
    color: green
    position: [0.211, 0.538]
bowls:
  bowl_1:
    center: [0.899, 0.701]
    radius: 0.063
  bowl_2:
    center: [0.491, 0.643]
    radius: 0.041
  bowl_3:
    center: [0.308, 0.113]
    radius: 0.045
  bowl_4:
    center: [0.26, 0.686]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.945, 0.201]
  radius: 0.098
- type: polygon
  color: blue
  vertices:
  - [0.063, 0.543]
  - [0.199, 0.345]
  - [0.302, 0.562]
- type: polygon
  color: green
  vertices:
  - [0.66, 0.353]
  - [0.826, 0.373]
  - [0.806, 0.539]
  - [0.64, 0.519]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 22.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.82, 1.18]
