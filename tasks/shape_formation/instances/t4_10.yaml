task: shape_formation
id: t4_10
tier: 4
seed: 7400011
reference: {answer: '[{"box": "blue_4", "place": [0.8929082709153087, 0.5261754322271948]}, {"box": "blue_2",
    "place": [0.7889000199664462, 0.4783973244962196]}, {"box": "blue_5", "place": [0.915180543818286,
    0.6603826962059496]}, {"box": "blue_6", "place": [1.0083619052656516, 0.5941481347018556]}, {"box":
    "red_5", "place": [0.25124167184283663, 0.4721862133201436]}, {"box": "red_2", "place": [0.22726876715939257,
    0.3788179140923853]}, {"box": "blue_1", "place": [0.7879002196309074, 0.6123705694584153]}, {"box":
    "blue_3", "place": [0.7986104502507049, 0.7264224058665535]}, {"box": "red_1", "place": [0.16985117739859631,
    0.5238381917311182]}, {"box": "red_4", "place": [0.13106220281172223, 0.3727651101088348]}, {"box":
    "red_3", "place": [0.09557618078745224, 0.4623925707475181]}]', cost: 11.459466, lower_bound: 10.578166,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3001}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.337, 0.635]
  red_2:
    color: red
    position: [0.31, 0.255]
  red_3:
    color: red
    position: [0.094, 0.268]
  red_4:
    color: red
    position: [0.146, 0.322]
  red_5:
    color: red
    position: [1.051, 0.264]
  blue_1:
    color: blue
    position: [0.247, 0.334]
  blue_2:
    color: blue
    position: [0.545, 0.417]
  blue_3:
    color: blue
    position: [0.646, 0.742]
  blue_4:
    color: blue
    position: [0.262, 0.106]
  blue_5:
    color: blue
    position: [0.794, 0.579]
  blue_6:
    color: blue
    position: [1.057, 0.578]
bowls:
  bowl_1:
    center: [0.95, 0.488]
    radius: 0.041
  bowl_2:
    center: [0.638, 0.084]
    radius: 0.05
  bowl_3:
    center: [0.424, 0.236]
    radius: 0.045
shapes:
- type: circle
  color: red
  center: [0.175, 0.442]
  radius: 0.082
- type: polygon
  color: blue
  vertices:
  - [0.789, 0.465]
  - [1.02, 0.601]
  - [0.787, 0.733]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 13.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.805, 1.195]
