task: shape_formation
id: t4_15
tier: 4
seed: 7400016
reference: {answer: '[{"box": "blue_4", "place": [0.6985432067788909, 0.3489339613708034]}, {"box": "red_1",
    "place": [0.42726666722224643, 0.4253440092785197]}, {"box": "red_4", "place": [0.2672059176498088,
    0.500662880851368]}, {"box": "red_2", "place": [0.25350347875592066, 0.39219690830854054]}, {"box":
    "blue_2", "place": [0.521349228536744, 0.475552207981043]}, {"box": "blue_5", "place": [0.6336030998312087,
    0.46593995408598754]}, {"box": "blue_3", "place": [0.7631620996436627, 0.44142879195930707]}, {"box":
    "red_5", "place": [0.3745974741155518, 0.5211489158793399]}, {"box": "blue_6", "place": [0.6125671090110673,
    0.2489617546640317]}, {"box": "red_3", "place": [0.3524264622564723, 0.3456472856822319]}, {"box":
    "blue_1", "place": [0.5648415139041842, 0.3510742877914727]}]', cost: 12.246738, lower_bound: 11.460421,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.251}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.844, 0.425]
  red_2:
    color: red
    position: [0.332, 0.389]
  red_3:
    color: red
    position: [0.885, 0.098]
  red_4:
    color: red
    position: [0.544, 0.489]
  red_5:
    color: red
    position: [1.052, 0.584]
  blue_1:
    color: blue
    position: [0.396, 0.225]
  blue_2:
    color: blue
    position: [0.158, 0.093]
  blue_3:
    color: blue
    position: [0.969, 0.667]
  blue_4:
    color: blue
    position: [0.806, 0.327]
  blue_5:
    color: blue
    position: [0.819, 0.684]
  blue_6:
    color: blue
    position: [0.405, 0.135]
bowls:
  bowl_1:
    center: [0.492, 0.393]
    radius: 0.044
  bowl_2:
    center: [0.979, 0.184]
    radius: 0.051
  bowl_3:
    center: [0.284, 0.191]
    radius: 0.042
shapes:
- type: circle
  color: red
  center: [0.335, 0.437]
  radius: 0.093
- type: polygon
  color: blue
  vertices:
  - [0.517, 0.488]
  - [0.604, 0.239]
  - [0.776, 0.439]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 14.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.828, 1.172]
