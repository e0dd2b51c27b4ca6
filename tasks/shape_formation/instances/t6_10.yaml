task: shape_formation
id: t6_10
tier: 6
seed: 7600011
reference: {answer: '[{"box": "green_2", "place": [0.2824, 0.12013333333333324]}, {"box": "blue_2", "place":
    [0.9946309027184486, 0.289156910689433]}, {"box": "green_1", "place": [0.2625333333333334, 0.2064]},
    {"box": "green_5", "place": [0.1216, 0.1338666666666667]}, {"box": "blue_1", "place": [1.1231096835167247,
    0.2426645892332474]}, {"box": "red_4", "place": [0.4751155214893796, 0.3162580830823217]}, {"box":
    "red_3", "place": [0.41500000000000004, 0.399]}, {"box": "green_6", "place": [0.15520000000000006,
    0.2084]}, {"box": "green_3", "place": [0.14146666666666666, 0.0476]}, {"box": "green_4", "place":
    [0.24879999999999997, 0.0456]}, {"box": "red_2", "place": [0.5723844785106205, 0.34786268305055484]},
    {"box": "blue_5", "place": [0.889451142980459, 0.3398009625098603]}, {"box": "blue_6", "place": [1.1144067227922312,
    0.3590123243518716]}, {"box": "red_1", "place": [0.5723844785106205, 0.4501373169494452]}, {"box":
    "blue_3", "place": [1.0904053836834002, 0.49351982894094526]}, {"box": "red_5", "place": [0.47511552148937963,
    0.48174191691767837]}, {"box": "blue_4", "place": [0.9939625727850507, 0.42781058760846374]}]', cost: 18.643363,
  lower_bound: 17.085452, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 1.8044}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.99, 0.372]
  red_2:
    color: red
    position: [0.642, 0.314]
  red_3:
    color: red
    position: [0.5, 0.392]
  red_4:
    color: red
    position: [0.96, 0.081]
  red_5:
    color: red
    position: [1.136, 0.748]
  blue_1:
    color: blue
    position: [0.054, 0.119]
  blue_2:
    color: blue
    position: [0.316, 0.173]
  blue_3:
    color: blue
    position: [0.828, 0.724]
  blue_4:
    color: blue
    position: [0.473, 0.561]
  blue_5:
    color: blue
    position: [0.611, 0.393]
  blue_6:
    color: blue
    position: [0.769, 0.436]
  green_1:
    color: green
    position: [1.036, 0.259]
  green_2:
    color: green
    position: [0.779, 0.207]
  green_3:
    color: green
    position: [0.025, 0.231]
  green_4:
    color: green
    position: [0.384, 0.061]
  green_5:
    color: green
    position: [0.11, 0.188]
  green_6:
    color: green
    position: [0.182, 0.469]
bowls:
  bowl_1:
    center: [0.121, 0.617]
    radius: 0.063
  bowl_2:
    center: [0.768, 0.552]
    radius: 0.051
  bowl_3:
    center: [1.129, 0.048]
    radius: 0.046
  bowl_4:
    center: [0.659, 0.148]
    radius: 0.054
shapes:
- type: circle
  color: red
  center: [0.502, 0.399]
  radius: 0.087
- type: polygon
  color: blue
  vertices:
  - [0.879, 0.331]
  - [1.136, 0.238]
  - [1.088, 0.507]
- type: polygon
  color: green
  vertices:
  - [0.123, 0.209]
  - [0.12, 0.048]
  - [0.281, 0.045]
  - [0.284, 0.206]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 22.4
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.813, 1.187]
