task: shape_formation
id: t4_12
tier: 4
seed: 7400013
reference: {answer: '[{"box": "blue_6", "place": [0.9094148894323321, 0.08535478869868379]}, {"box": "red_3",
    "place": [0.9302430113261898, 0.3839680095778268]}, {"box": "blue_5", "place": [0.950989959286907,
    0.25604127713050046]}, {"box": "red_4", "place": [0.8529886062002295, 0.3017004239300459]}, {"box":
    "red_2", "place": [0.875874811990247, 0.4828633970367379]}, {"box": "red_1", "place": [0.7650190117675445,
    0.46171652216915415]}, {"box": "red_5", "place": [0.750874558715789, 0.3497516472862353]}, {"box":
    "blue_1", "place": [0.8708895521559771, 0.18645404843550506]}, {"box": "blue_4", "place": [0.8092659686045179,
    0.12040691098841874]}, {"box": "blue_3", "place": [0.9769508056430645, 0.16920704051498817]}, {"box":
    "blue_2", "place": [0.9968961452464694, 0.06499264108719707]}]', cost: 12.993611, lower_bound: 11.758832,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.2806}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.794, 0.646]
  red_2:
    color: red
    position: [0.892, 0.527]
  red_3:
    color: red
    position: [1.094, 0.564]
  red_4:
    color: red
    position: [1.007, 0.549]
  red_5:
    color: red
    position: [0.457, 0.454]
  blue_1:
    color: blue
    position: [0.684, 0.286]
  blue_2:
    color: blue
    position: [1.129, 0.104]
  blue_3:
    color: blue
    position: [0.196, 0.706]
  blue_4:
    color: blue
    position: [0.762, 0.13]
  blue_5:
    color: blue
    position: [1.056, 0.774]
  blue_6:
    color: blue
    position: [0.071, 0.056]
bowls:
  bowl_1:
    center: [0.079, 0.424]
    radius: 0.068
  bowl_2:
    center: [0.536, 0.397]
    radius: 0.041
  bowl_3:
    center: [0.745, 0.224]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.835, 0.396]
  radius: 0.096
- type: polygon
  color: blue
  vertices:
  - [0.959, 0.263]
  - [0.799, 0.124]
  - [0.999, 0.054]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 15.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.811, 1.189]
