task: shape_formation
id: t4_06
tier: 4
seed: 7400007
reference: {answer: '[{"box": "blue_3", "place": [0.21141216497339496, 0.5337308310377828]}, {"box": "blue_2",
    "place": [0.2632778453709748, 0.56125335862916]}, {"box": "blue_1", "place": [0.11313738832446499,
    0.5979102770125944]}, {"box": "red_5", "place": [0.9138065044950046, 0.2306929734339735]}, {"box":
    "blue_6", "place": [0.11623944659706353, 0.6567445970616546]}, {"box": "red_2", "place": [0.853, 0.14700000000000005]},
    {"box": "red_1", "place": [0.9138065044950046, 0.06330702656602649]}, {"box": "red_3", "place": [1.0121934955049954,
    0.09527489779826234]}, {"box": "red_4", "place": [1.0121934955049954, 0.1987251022017376]}, {"box":
    "blue_4", "place": [0.269761028098759, 0.6784493540929513]}, {"box": "blue_5", "place": [0.22071833979119035,
    0.7102337911849634]}]', cost: 13.889335, lower_bound: 13.467897, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 0.2669}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.923, 0.147]
  red_2:
    color: red
    position: [0.072, 0.626]
  red_3:
    color: red
    position: [1.08, 0.148]
  red_4:
    color: red
    position: [1.153, 0.169]
  red_5:
    color: red
    position: [0.169, 0.629]
  blue_1:
    color: blue
    position: [0.155, 0.191]
  blue_2:
    color: blue
    position: [0.478, 0.426]
  blue_3:
    color: blue
    position: [0.283, 0.033]
  blue_4:
    color: blue
    position: [1.166, 0.722]
  blue_5:
    color: blue
    position: [0.766, 0.725]
  blue_6:
    color: blue
    position: [1.038, 0.247]
bowls:
  bowl_1:
    center: [0.636, 0.588]
    radius: 0.065
  bowl_2:
    center: [0.955, 0.528]
    radius: 0.046
  bowl_3:
    center: [0.403, 0.32]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [0.941, 0.147]
  radius: 0.088
- type: polygon
  color: blue
  vertices:
  - [0.064, 0.63]
  - [0.26, 0.502]
  - [0.273, 0.737]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 16.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.819, 1.181]
