task: shape_formation
id: t4_00
tier: 4
seed: 7400001
reference: {answer: '[{"box": "red_3", "place": [0.4044264622564723, 0.3206472856822319]}, {"box": "blue_6",
    "place": [0.1145288774191213, 0.5794390365596328]}, {"box": "red_1", "place": [0.30550347875592065,
    0.3671969083085405]}, {"box": "blue_4", "place": [0.069586632257364, 0.6743171096788982]}, {"box":
    "blue_1", "place": [0.2036887876868544, 0.7092549789919783]}, {"box": "red_2", "place": [0.42659747411555177,
    0.4961489158793398]}, {"box": "blue_2", "place": [0.2262465755156639, 0.661745021547982]}, {"box":
    "blue_5", "place": [0.1667488585052213, 0.575248340515994]}, {"box": "red_5", "place": [0.31920591764980877,
    0.47566288085136804]}, {"box": "red_4", "place": [0.4792666672222464, 0.40034400927851965]}, {"box":
    "blue_3", "place": [0.09905030270863638, 0.7177662433203501]}]', cost: 12.881778, lower_bound: 12.177815,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3067}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.094, 0.085]
  red_2:
    color: red
    position: [0.461, 0.686]
  red_3:
    color: red
    position: [0.374, 0.058]
  red_4:
    color: red
    position: [0.644, 0.517]
  red_5:
    color: red
    position: [0.315, 0.532]
  blue_1:
    color: blue
    position: [0.277, 0.701]
  blue_2:
    color: blue
    position: [0.929, 0.539]
  blue_3:
    color: blue
    position: [1.032, 0.533]
  blue_4:
    color: blue
    position: [0.152, 0.19]
  blue_5:
    color: blue
    position: [0.304, 0.487]
  blue_6:
    color: blue
    position: [0.318, 0.107]
bowls:
  bowl_1:
    center: [0.554, 0.19]
    radius: 0.059
  bowl_2:
    center: [0.148, 0.47]
    radius: 0.067
  bowl_3:
    center: [1.13, 0.449]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.387, 0.412]
  radius: 0.093
- type: polygon
  color: blue
  vertices:
  - [0.137, 0.532]
  - [0.256, 0.705]
  - [0.047, 0.722]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 15.5
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.809, 1.191]
