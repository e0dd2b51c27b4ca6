task: shape_formation
id: t5_02
tier: 5
seed: 7500003
reference: {answer: '[{"box": "green_3", "place": [0.483, 0.044]}, {"box": "blue_1", "place": [0.17559999999999998,
    0.4656]}, {"box": "green_2", "place": [0.5036666666666667, 0.15866666666666668]}, {"box": "red_4",
    "place": [1.008890554272278, 0.563026836083567]}, {"box": "blue_6", "place": [0.2810666666666667,
    0.6464000000000001]}, {"box": "green_4", "place": [0.545, 0.388]}, {"box": "red_2", "place": [0.8813830688368273,
    0.4575434704813247]}, {"box": "blue_5", "place": [0.3764, 0.4642666666666667]}, {"box": "red_1", "place":
    [0.9225372248009498, 0.6178283253732596]}, {"box": "red_5", "place": [0.8437332649818091, 0.5526360201833425]},
    {"box": "red_3", "place": [0.983455887108136, 0.46396534787850635]}, {"box": "blue_3", "place": [0.3964,
    0.5684]}, {"box": "blue_4", "place": [0.19560000000000005, 0.5697333333333334]}, {"box": "green_1",
    "place": [0.5243333333333333, 0.2733333333333333]}, {"box": "blue_2", "place": [0.2909333333333334,
    0.3876]}]', cost: 17.844622, lower_bound: 16.416563, bound_method: 'the larger of the least f-value
    left open by A* after 200000 expansions and: each box moved once (2 handling + distance to its outline
    / v_max), home to the nearest box, the least start-to-outline distance per later empty leg', proven: false,
  solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan, seconds: 0.5778}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.086, 0.31]
  red_2:
    color: red
    position: [0.648, 0.318]
  red_3:
    color: red
    position: [0.9, 0.351]
  red_4:
    color: red
    position: [0.286, 0.109]
  red_5:
    color: red
    position: [0.719, 0.523]
  blue_1:
    color: blue
    position: [0.464, 0.132]
  blue_2:
    color: blue
    position: [0.925, 0.095]
  blue_3:
    color: blue
    position: [1.091, 0.193]
  blue_4:
    color: blue
    position: [0.232, 0.589]
  blue_5:
    color: blue
    position: [0.896, 0.183]
  blue_6:
    color: blue
    position: [0.757, 0.708]
  green_1:
    color: green
    position: [0.131, 0.57]
  green_2:
    color: green
    position: [0.238, 0.46]
  green_3:
    color: green
    position: [0.954, 0.228]
  green_4:
    color: green
    position: [0.389, 0.423]
bowls:
  bowl_1:
    center: [0.699, 0.216]
    radius: 0.057
  bowl_2:
    center: [0.397, 0.313]
    radius: 0.056
  bowl_3:
    center: [0.209, 0.231]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.928, 0.531]
  radius: 0.087
- type: polygon
  color: blue
  vertices:
  - [0.141, 0.489]
  - [0.314, 0.372]
  - [0.431, 0.545]
  - [0.258, 0.662]
- type: line
  color: green
  start: [0.483, 0.044]
  end: [0.545, 0.388]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 21.5
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.817, 1.183]
