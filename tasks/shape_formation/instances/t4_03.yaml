task: shape_formation
id: t4_03
tier: 4
seed: 7400004
reference: {answer: '[{"box": "blue_1", "place": [0.7966163454190728, 0.279134704483608]}, {"box": "red_5",
    "place": [0.6398552670312024, 0.19980281359599997]}, {"box": "blue_6", "place": [0.8193830589655924,
    0.19608862654954692]}, {"box": "blue_3", "place": [0.8965498700363332, 0.25972619152346965]}, {"box":
    "red_3", "place": [0.6153002754023296, 0.39417558682505494]}, {"box": "blue_4", "place": [0.7796051138528015,
    0.3776997814999445]}, {"box": "blue_5", "place": [0.9566264515786175, 0.3204901510079616]}, {"box":
    "red_2", "place": [0.6981878142353912, 0.3059093230571233]}, {"box": "red_1", "place": [0.5209162313755945,
    0.22249164808934513]}, {"box": "red_4", "place": [0.505740411955482, 0.3426206284324767]}, {"box":
    "blue_2", "place": [0.8628909673647931, 0.3553916610875771]}]', cost: 12.492868, lower_bound: 11.744117,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.2329}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.467, 0.276]
  red_2:
    color: red
    position: [1.125, 0.688]
  red_3:
    color: red
    position: [0.862, 0.634]
  red_4:
    color: red
    position: [0.198, 0.465]
  red_5:
    color: red
    position: [0.837, 0.202]
  blue_1:
    color: blue
    position: [0.634, 0.313]
  blue_2:
    color: blue
    position: [0.053, 0.771]
  blue_3:
    color: blue
    position: [1.01, 0.026]
  blue_4:
    color: blue
    position: [0.452, 0.547]
  blue_5:
    color: blue
    position: [0.902, 0.526]
  blue_6:
    color: blue
    position: [0.565, 0.065]
bowls:
  bowl_1:
    center: [0.434, 0.051]
    radius: 0.047
  bowl_2:
    center: [0.692, 0.722]
    radius: 0.047
  bowl_3:
    center: [0.264, 0.255]
    radius: 0.068
shapes:
- type: circle
  color: red
  center: [0.596, 0.293]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.966, 0.317]
  - [0.778, 0.387]
  - [0.812, 0.19]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 15.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.8, 1.2]
