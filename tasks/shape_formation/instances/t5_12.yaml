task: shape_formation
id: t5_12
tier: 5
seed: 7500013
reference: {answer: '[{"box": "green_2", "place": [0.662, 0.04199999999999998]}, {"box": "green_1", "place":
    [0.6293333333333333, 0.15333333333333332]}, {"box": "red_1", "place": [0.2262186238908342, 0.3582131133297467]},
    {"box": "blue_2", "place": [0.6868000000000001, 0.466]}, {"box": "red_3", "place": [0.3334158604759312,
    0.4262425483100548]}, {"box": "blue_6", "place": [0.7273333333333334, 0.5518666666666666]}, {"box":
    "blue_3", "place": [0.8185333333333333, 0.5993333333333333]}, {"box": "blue_4", "place": [0.9012,
    0.506]}, {"box": "green_3", "place": [0.5966666666666667, 0.26466666666666666]}, {"box": "blue_1",
    "place": [0.8606666666666667, 0.4201333333333333]}, {"box": "green_4", "place": [0.564, 0.376]}, {"box":
    "red_2", "place": [0.3018417908928585, 0.5492154302197853]}, {"box": "red_4", "place": [0.1751307061422684,
    0.5571874159542176]}, {"box": "blue_5", "place": [0.7694666666666667, 0.3726666666666666]}, {"box":
    "red_5", "place": [0.12839301859810787, 0.43914149218619575]}]', cost: 17.974127, lower_bound: 16.799921,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3944}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.552, 0.139]
  red_2:
    color: red
    position: [0.612, 0.734]
  red_3:
    color: red
    position: [0.789, 0.507]
  red_4:
    color: red
    position: [0.163, 0.762]
  red_5:
    color: red
    position: [1.165, 0.151]
  blue_1:
    color: blue
    position: [0.678, 0.121]
  blue_2:
    color: blue
    position: [0.233, 0.512]
  blue_3:
    color: blue
    position: [0.741, 0.668]
  blue_4:
    color: blue
    position: [1.057, 0.538]
  blue_5:
    color: blue
    position: [0.089, 0.057]
  blue_6:
    color: blue
    position: [0.287, 0.703]
  green_1:
    color: green
    position: [1.085, 0.153]
  green_2:
    color: green
    position: [1.063, 0.046]
  green_3:
    color: green
    position: [1.097, 0.3]
  green_4:
    color: green
    position: [0.907, 0.465]
bowls:
  bowl_1:
    center: [0.122, 0.357]
    radius: 0.041
  bowl_2:
    center: [0.752, 0.064]
    radius: 0.048
  bowl_3:
    center: [0.973, 0.698]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.233, 0.466]
  radius: 0.108
- type: polygon
  color: blue
  vertices:
  - [0.926, 0.478]
  - [0.802, 0.618]
  - [0.662, 0.494]
  - [0.786, 0.354]
- type: line
  color: green
  start: [0.564, 0.376]
  end: [0.662, 0.042]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 21.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.827, 1.173]
