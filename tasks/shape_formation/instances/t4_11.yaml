task: shape_formation
id: t4_11
tier: 4
seed: 7400012
reference: {answer: '[{"box": "blue_5", "place": [0.5337171019597741, 0.2884646578205019]}, {"box": "blue_1",
    "place": [0.6625778960935147, 0.26748731924059066]}, {"box": "red_1", "place": [0.8920590525523102,
    0.1661239281947784]}, {"box": "red_2", "place": [1.0211166388723558, 0.1742435432946632]}, {"box":
    "red_3", "place": [0.9440930428517755, 0.3687829401271099]}, {"box": "blue_3", "place": [0.6572492518679717,
    0.4400019628410206]}, {"box": "blue_4", "place": [0.5927040599289527, 0.4504437582160512]}, {"box":
    "blue_2", "place": [0.5101121797868581, 0.3493312746481535]}, {"box": "red_4", "place": [0.8444558522758505,
    0.286355887588134]}, {"box": "blue_6", "place": [0.703747755603915, 0.3180058885230616]}, {"box":
    "red_5", "place": [1.0532754134477076, 0.29949370079531457]}]', cost: 11.68463, lower_bound: 10.991174,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3148}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.769, 0.243]
  red_2:
    color: red
    position: [0.996, 0.13]
  red_3:
    color: red
    position: [0.879, 0.439]
  red_4:
    color: red
    position: [0.207, 0.587]
  red_5:
    color: red
    position: [0.053, 0.729]
  blue_1:
    color: blue
    position: [0.644, 0.309]
  blue_2:
    color: blue
    position: [0.156, 0.777]
  blue_3:
    color: blue
    position: [0.836, 0.54]
  blue_4:
    color: blue
    position: [0.611, 0.506]
  blue_5:
    color: blue
    position: [0.565, 0.218]
  blue_6:
    color: blue
    position: [0.776, 0.447]
bowls:
  bowl_1:
    center: [0.504, 0.69]
    radius: 0.059
  bowl_2:
    center: [1.103, 0.546]
    radius: 0.064
  bowl_3:
    center: [0.879, 0.712]
    radius: 0.065
shapes:
- type: circle
  color: red
  center: [0.951, 0.259]
  radius: 0.11
- type: polygon
  color: blue
  vertices:
  - [0.634, 0.501]
  - [0.469, 0.299]
  - [0.727, 0.257]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 14.1
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.846, 1.154]
