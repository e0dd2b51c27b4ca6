task: shape_formation
id: t5_03
tier: 5
seed: 7500004
reference: {answer: '[{"box": "red_1", "place": [0.8547293254933305, 0.13943800677155896]}, {"box": "red_4",
    "place": [0.9771326049058977, 0.11608833243860192]}, {"box": "red_5", "place": [1.0371641583393347,
    0.22528532275781624]}, {"box": "blue_2", "place": [0.6295333333333333, 0.39093333333333335]}, {"box":
    "blue_3", "place": [0.4471333333333333, 0.43973333333333336]}, {"box": "green_4", "place": [0.39299999999999996,
    0.19566666666666668]}, {"box": "blue_4", "place": [0.39246666666666663, 0.3290666666666666]}, {"box":
    "green_2", "place": [0.293, 0.267]}, {"box": "blue_1", "place": [0.48660000000000003, 0.2688]}, {"box":
    "blue_5", "place": [0.5354000000000001, 0.45119999999999993]}, {"box": "red_2", "place": [0.9518624193460868,
    0.316122448577241]}, {"box": "blue_6", "place": [0.5748666666666666, 0.2802666666666666]}, {"box":
    "green_1", "place": [0.493, 0.12433333333333335]}, {"box": "red_3", "place": [0.8391114919153505,
    0.2630658894547818]}, {"box": "green_3", "place": [0.593, 0.05299999999999999]}]', cost: 15.143447,
  lower_bound: 13.989192, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 0.4897}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.874, 0.197]
  red_2:
    color: red
    position: [1.033, 0.736]
  red_3:
    color: red
    position: [0.601, 0.188]
  red_4:
    color: red
    position: [0.907, 0.124]
  red_5:
    color: red
    position: [1.046, 0.153]
  blue_1:
    color: blue
    position: [0.129, 0.113]
  blue_2:
    color: blue
    position: [1.017, 0.305]
  blue_3:
    color: blue
    position: [0.784, 0.558]
  blue_4:
    color: blue
    position: [0.268, 0.304]
  blue_5:
    color: blue
    position: [0.628, 0.457]
  blue_6:
    color: blue
    position: [1.065, 0.098]
  green_1:
    color: green
    position: [0.502, 0.375]
  green_2:
    color: green
    position: [0.405, 0.548]
  green_3:
    color: green
    position: [1.169, 0.623]
  green_4:
    color: green
    position: [0.49, 0.464]
bowls:
  bowl_1:
    center: [0.69, 0.25]
    radius: 0.063
  bowl_2:
    center: [0.91, 0.718]
    radius: 0.042
  bowl_3:
    center: [0.391, 0.675]
    radius: 0.055
shapes:
- type: circle
  color: red
  center: [0.932, 0.212]
  radius: 0.106
- type: polygon
  color: blue
  vertices:
  - [0.387, 0.318]
  - [0.553, 0.236]
  - [0.635, 0.402]
  - [0.469, 0.484]
- type: line
  color: green
  start: [0.293, 0.267]
  end: [0.593, 0.053]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 18.2
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.837, 1.163]
