task: shape_formation
id: t4_14
tier: 4
seed: 7400015
reference: {answer: '[{"box": "red_2", "place": [0.8328115294937453, 0.48609932729367744]}, {"box": "blue_6",
    "place": [0.27411060229958656, 0.4450906550930502]}, {"box": "red_4", "place": [0.7321884705062548,
    0.6245950864665639]}, {"box": "blue_4", "place": [0.2005112183181316, 0.5251671061019634]}, {"box":
    "blue_5", "place": [0.1018646562107392, 0.4841061005547239]}, {"box": "blue_1", "place": [0.16839018340561146,
    0.42158397739570885]}, {"box": "red_5", "place": [0.7321884705062547, 0.4534049135334362]}, {"box":
    "blue_2", "place": [0.253268164967402, 0.35667728561316314]}, {"box": "red_3", "place": [0.67, 0.539]},
    {"box": "red_1", "place": [0.8328115294937453, 0.5919006727063226]}, {"box": "blue_3", "place": [0.2876099522409839,
    0.551085550929207]}]', cost: 13.567746, lower_bound: 12.903708, bound_method: 'the larger of the least
    f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance to
    its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 0.6465}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.136, 0.608]
  red_2:
    color: red
    position: [0.762, 0.074]
  red_3:
    color: red
    position: [0.119, 0.187]
  red_4:
    color: red
    position: [0.475, 0.663]
  red_5:
    color: red
    position: [0.24, 0.169]
  blue_1:
    color: blue
    position: [0.114, 0.119]
  blue_2:
    color: blue
    position: [1.109, 0.153]
  blue_3:
    color: blue
    position: [0.841, 0.764]
  blue_4:
    color: blue
    position: [0.676, 0.593]
  blue_5:
    color: blue
    position: [0.283, 0.734]
  blue_6:
    color: blue
    position: [0.735, 0.463]
bowls:
  bowl_1:
    center: [1.112, 0.427]
    radius: 0.06
  bowl_2:
    center: [0.132, 0.651]
    radius: 0.046
  bowl_3:
    center: [0.402, 0.127]
    radius: 0.042
shapes:
- type: circle
  color: red
  center: [0.76, 0.539]
  radius: 0.09
- type: polygon
  color: blue
  vertices:
  - [0.092, 0.48]
  - [0.262, 0.35]
  - [0.289, 0.562]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 16.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.812, 1.188]
