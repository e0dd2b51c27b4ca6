task: shape_formation
id: t7_08
tier: 7
seed: 7700009
reference: {answer: '[{"box": "green_6", "place": [0.6429999999999999, 0.15566666666666668]}, {"box":
    "red_1", "place": [0.4727664445218706, 0.5620382535551398]}, {"box": "yellow_1", "place": [0.9056666666666666,
    0.6043333333333333]}, {"box": "red_4", "place": [0.47276644452187055, 0.6619617464448602]}, {"box":
    "green_1", "place": [0.5430000000000001, 0.29900000000000004]}, {"box": "yellow_3", "place": [0.991,
    0.415]}, {"box": "blue_3", "place": [0.32625565021061825, 0.263733918969499]}, {"box": "red_5", "place":
    [0.319, 0.612]}, {"box": "blue_6", "place": [0.1968654742012766, 0.4352737485656206]}, {"box": "blue_4",
    "place": [0.17282695996523156, 0.2980538964681968]}, {"box": "green_2", "place": [0.649, 0.3303333333333333]},
    {"box": "red_3", "place": [0.3777335554781295, 0.692839803885088]}, {"box": "yellow_4", "place": [0.863,
    0.699]}, {"box": "green_3", "place": [0.7176666666666667, 0.29299999999999987]}, {"box": "blue_1",
    "place": [0.38599868087631484, 0.32376745851934413]}, {"box": "yellow_2", "place": [0.9483333333333334,
    0.5096666666666667]}, {"box": "blue_5", "place": [0.1952897654332196, 0.2162462889929613]}, {"box":
    "red_2", "place": [0.3777335554781295, 0.5311601961149119]}, {"box": "green_4", "place": [0.5743333333333333,
    0.1930000000000001]}, {"box": "green_5", "place": [0.7489999999999999, 0.18699999999999997]}, {"box":
    "blue_2", "place": [0.2791420503452101, 0.4131475373280719]}]', cost: 23.8216, lower_bound: 22.249904,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.0633}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.657, 0.252]
  red_2:
    color: red
    position: [0.442, 0.022]
  red_3:
    color: red
    position: [0.862, 0.327]
  red_4:
    color: red
    position: [0.948, 0.664]
  red_5:
    color: red
    position: [0.301, 0.357]
  blue_1:
    color: blue
    position: [0.794, 0.412]
  blue_2:
    color: blue
    position: [1.162, 0.499]
  blue_3:
    color: blue
    position: [1.007, 0.468]
  blue_4:
    color: blue
    position: [0.094, 0.414]
  blue_5:
    color: blue
    position: [1.137, 0.422]
  blue_6:
    color: blue
    position: [0.28, 0.704]
  green_1:
    color: green
    position: [0.336, 0.625]
  green_2:
    color: green
    position: [0.611, 0.401]
  green_3:
    color: green
    position: [1.166, 0.745]
  green_4:
    color: green
    position: [0.233, 0.681]
  green_5:
    color: green
    position: [0.709, 0.185]
  green_6:
    color: green
    position: [0.572, 0.043]
  yellow_1:
    color: yellow
    position: [0.484, 0.634]
  yellow_2:
    color: yellow
    position: [0.622, 0.506]
  yellow_3:
    color: yellow
    position: [0.563, 0.409]
  yellow_4:
    color: yellow
    position: [0.142, 0.743]
bowls:
  bowl_1:
    center: [0.938, 0.097]
    radius: 0.057
  bowl_2:
    center: [0.285, 0.526]
    radius: 0.064
  bowl_3:
    center: [0.11, 0.528]
    radius: 0.047
  bowl_4:
    center: [0.076, 0.179]
    radius: 0.043
shapes:
- type: circle
  color: red
  center: [0.404, 0.612]
  radius: 0.085
- type: polygon
  color: blue
  vertices:
  - [0.156, 0.202]
  - [0.418, 0.297]
  - [0.204, 0.476]
- type: polygon
  color: green
  vertices:
  - [0.59, 0.14]
  - [0.749, 0.187]
  - [0.702, 0.346]
  - [0.543, 0.299]
- type: line
  color: yellow
  start: [0.863, 0.699]
  end: [0.991, 0.415]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 28.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.807, 1.193]
