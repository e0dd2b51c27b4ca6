task: shape_formation
id: t4_18
tier: 4
seed: 7400019
reference: {answer: '[{"box": "blue_6", "place": [0.6191705490872521, 0.13669120236515306]}, {"box": "red_3",
    "place": [0.41795742752749554, 0.2966260388074322]}, {"box": "red_1", "place": [0.3240425724725043,
    0.2661112526312071]}, {"box": "red_2", "place": [0.26599999999999996, 0.346]}, {"box": "red_4", "place":
    [0.3240425724725044, 0.4258887473687929]}, {"box": "blue_2", "place": [0.5162882317352048, 0.1296992002150139]},
    {"box": "blue_4", "place": [0.6488305553466591, 0.2369302177019243]}, {"box": "blue_3", "place": [0.706377004855121,
    0.15136114930238526]}, {"box": "red_5", "place": [0.41795742752749554, 0.39537396119256774]}, {"box":
    "blue_1", "place": [0.5924791167747048, 0.3048091934430811]}, {"box": "blue_5", "place": [0.5469637921564391,
    0.21227803899935427]}]', cost: 11.029765, lower_bound: 10.55065, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 0.3237}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.279, 0.28]
  red_2:
    color: red
    position: [0.053, 0.328]
  red_3:
    color: red
    position: [0.616, 0.183]
  red_4:
    color: red
    position: [0.215, 0.373]
  red_5:
    color: red
    position: [0.769, 0.354]
  blue_1:
    color: blue
    position: [0.701, 0.668]
  blue_2:
    color: blue
    position: [0.175, 0.323]
  blue_3:
    color: blue
    position: [1.145, 0.358]
  blue_4:
    color: blue
    position: [0.697, 0.303]
  blue_5:
    color: blue
    position: [0.795, 0.498]
  blue_6:
    color: blue
    position: [0.85, 0.06]
bowls:
  bowl_1:
    center: [0.983, 0.057]
    radius: 0.048
  bowl_2:
    center: [0.59, 0.518]
    radius: 0.057
  bowl_3:
    center: [0.931, 0.54]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.35, 0.346]
  radius: 0.084
- type: polygon
  color: blue
  vertices:
  - [0.506, 0.129]
  - [0.712, 0.143]
  - [0.597, 0.314]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 13.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.806, 1.194]
