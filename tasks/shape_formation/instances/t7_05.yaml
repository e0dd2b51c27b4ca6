task: shape_formation
id: t7_05
tier: 7
seed: 7700006
reference: {answer: '[{"box": "red_2", "place": [0.4759531472970794, 0.1744115353753005]}, {"box": "green_2",
    "place": [0.841, 0.21666666666666676]}, {"box": "blue_5", "place": [0.7077388143024013, 0.4866686415809546]},
    {"box": "green_4", "place": [0.989, 0.3493333333333333]}, {"box": "red_5", "place": [0.6210478721029369,
    0.29444433071578313]}, {"box": "red_1", "place": [0.522783738566598, 0.3568046461143989]}, {"box":
    "blue_2", "place": [0.5131030426890588, 0.5582508172511935]}, {"box": "green_6", "place": [0.791,
    0.332]}, {"box": "blue_4", "place": [0.634133469579646, 0.590758989763128]}, {"box": "yellow_1", "place":
    [0.2516666666666667, 0.21233333333333332]}, {"box": "blue_6", "place": [0.5809776088931045, 0.47547170351640744]},
    {"box": "red_4", "place": [0.5921049749851204, 0.1817191889651969]}, {"box": "green_1", "place": [0.9236666666666666,
    0.184]}, {"box": "blue_1", "place": [0.6698416187743317, 0.3871069296457489]}, {"box": "green_3",
    "place": [0.9063333333333333, 0.38199999999999995]}, {"box": "blue_3", "place": [0.7397797921005888,
    0.607823588880351]}, {"box": "green_5", "place": [1.039, 0.234]}, {"box": "yellow_3", "place": [0.325,
    0.107]}, {"box": "yellow_4", "place": [0.10499999999999998, 0.423]}, {"box": "yellow_2", "place":
    [0.17833333333333337, 0.3176666666666666]}, {"box": "red_3", "place": [0.43311026704826555, 0.28262029882932066]}]',
  cost: 20.585746, lower_bound: 18.979249, bound_method: 'the larger of the least f-value left open by
    A* after 200000 expansions and: each box moved once (2 handling + distance to its outline / v_max),
    home to the nearest box, the least start-to-outline distance per later empty leg', proven: false,
  solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan, seconds: 6.362}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.514, 0.35]
  red_2:
    color: red
    position: [0.551, 0.062]
  red_3:
    color: red
    position: [0.193, 0.628]
  red_4:
    color: red
    position: [0.608, 0.166]
  red_5:
    color: red
    position: [1.084, 0.413]
  blue_1:
    color: blue
    position: [0.968, 0.063]
  blue_2:
    color: blue
    position: [0.352, 0.438]
  blue_3:
    color: blue
    position: [0.98, 0.548]
  blue_4:
    color: blue
    position: [1.027, 0.508]
  blue_5:
    color: blue
    position: [0.85, 0.381]
  blue_6:
    color: blue
    position: [0.255, 0.377]
  green_1:
    color: green
    position: [0.708, 0.105]
  green_2:
    color: green
    position: [0.485, 0.046]
  green_3:
    color: green
    position: [0.791, 0.485]
  green_4:
    color: green
    position: [0.714, 0.555]
  green_5:
    color: green
    position: [1.033, 0.562]
  green_6:
    color: green
    position: [0.571, 0.66]
  yellow_1:
    color: yellow
    position: [0.326, 0.513]
  yellow_2:
    color: yellow
    position: [0.058, 0.416]
  yellow_3:
    color: yellow
    position: [1.11, 0.324]
  yellow_4:
    color: yellow
    position: [0.02, 0.519]
bowls:
  bowl_1:
    center: [0.365, 0.717]
    radius: 0.061
  bowl_2:
    center: [0.89, 0.589]
    radius: 0.063
  bowl_3:
    center: [0.298, 0.301]
    radius: 0.045
  bowl_4:
    center: [0.091, 0.318]
    radius: 0.056
shapes:
- type: circle
  color: red
  center: [0.529, 0.258]
  radius: 0.099
- type: polygon
  color: blue
  vertices:
  - [0.501, 0.555]
  - [0.679, 0.378]
  - [0.743, 0.62]
- type: polygon
  color: green
  vertices:
  - [0.866, 0.159]
  - [1.039, 0.234]
  - [0.964, 0.407]
  - [0.791, 0.332]
- type: line
  color: yellow
  start: [0.325, 0.107]
  end: [0.105, 0.423]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 24.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.839, 1.161]
