task: shape_formation
id: t7_09
tier: 7
seed: 7700010
reference: {answer: '[{"box": "green_4", "place": [0.6213333333333333, 0.21433333333333354]}, {"box":
    "green_2", "place": [0.7133333333333334, 0.18766666666666665]}, {"box": "blue_2", "place": [0.2833410579942594,
    0.3253496327839915]}, {"box": "green_5", "place": [0.556, 0.3330000000000001]}, {"box": "green_1",
    "place": [0.6746666666666666, 0.3983333333333333]}, {"box": "yellow_2", "place": [0.922, 0.521]},
    {"box": "red_3", "place": [0.8747107164318697, 0.7163663104815399]}, {"box": "red_1", "place": [0.8747107164318697,
    0.5976336895184602]}, {"box": "blue_5", "place": [0.28587012505305465, 0.5457168517303926]}, {"box":
    "yellow_1", "place": [0.9840000000000001, 0.405]}, {"box": "yellow_3", "place": [1.108, 0.173]}, {"box":
    "green_3", "place": [0.7666666666666666, 0.3716666666666666]}, {"box": "yellow_4", "place": [1.046,
    0.28900000000000003]}, {"box": "green_6", "place": [0.832, 0.253]}, {"box": "blue_3", "place": [0.3078112513084572,
    0.4631817420639631]}, {"box": "blue_1", "place": [0.15436935097135937, 0.49771656917585744]}, {"box":
    "blue_4", "place": [0.2010090964151738, 0.3470764609591996]}, {"box": "blue_6", "place": [0.09387923415113643,
    0.4371856909009133]}, {"box": "red_5", "place": [0.7617892835681304, 0.5609432918541896]}, {"box":
    "red_4", "place": [0.6920000000000001, 0.657]}, {"box": "red_2", "place": [0.7617892835681304, 0.7530567081458106]}]',
  cost: 20.730793, lower_bound: 19.19458, bound_method: 'the larger of the least f-value left open by
    A* after 200000 expansions and: each box moved once (2 handling + distance to its outline / v_max),
    home to the nearest box, the least start-to-outline distance per later empty leg', proven: false,
  solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan, seconds: 2.3534}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.881, 0.638]
  red_2:
    color: red
    position: [0.591, 0.685]
  red_3:
    color: red
    position: [1.027, 0.625]
  red_4:
    color: red
    position: [0.404, 0.507]
  red_5:
    color: red
    position: [0.132, 0.339]
  blue_1:
    color: blue
    position: [0.232, 0.43]
  blue_2:
    color: blue
    position: [0.708, 0.051]
  blue_3:
    color: blue
    position: [0.8, 0.299]
  blue_4:
    color: blue
    position: [0.21, 0.302]
  blue_5:
    color: blue
    position: [0.923, 0.587]
  blue_6:
    color: blue
    position: [0.125, 0.283]
  green_1:
    color: green
    position: [0.276, 0.267]
  green_2:
    color: green
    position: [0.641, 0.117]
  green_3:
    color: green
    position: [1.17, 0.187]
  green_4:
    color: green
    position: [0.413, 0.031]
  green_5:
    color: green
    position: [0.268, 0.219]
  green_6:
    color: green
    position: [1.053, 0.172]
  yellow_1:
    color: yellow
    position: [0.165, 0.47]
  yellow_2:
    color: yellow
    position: [0.481, 0.539]
  yellow_3:
    color: yellow
    position: [1.049, 0.103]
  yellow_4:
    color: yellow
    position: [0.548, 0.262]
bowls:
  bowl_1:
    center: [0.968, 0.724]
    radius: 0.054
  bowl_2:
    center: [1.119, 0.495]
    radius: 0.067
  bowl_3:
    center: [0.322, 0.681]
    radius: 0.063
  bowl_4:
    center: [1.122, 0.317]
    radius: 0.054
shapes:
- type: circle
  color: red
  center: [0.793, 0.657]
  radius: 0.101
- type: polygon
  color: blue
  vertices:
  - [0.276, 0.284]
  - [0.325, 0.56]
  - [0.062, 0.464]
- type: polygon
  color: green
  vertices:
  - [0.654, 0.155]
  - [0.832, 0.253]
  - [0.734, 0.431]
  - [0.556, 0.333]
- type: line
  color: yellow
  start: [0.922, 0.521]
  end: [1.108, 0.173]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 24.9
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.842, 1.158]
