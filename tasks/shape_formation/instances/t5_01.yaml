task: shape_formation
id: t5_01
tier: 5
seed: 7500002
reference: {answer: '[{"box": "green_4", "place": [0.597, 0.627]}, {"box": "red_1", "place": [0.348051699627301,
    0.5213881398163107]}, {"box": "blue_5", "place": [0.6020666666666666, 0.1584]}, {"box": "green_2",
    "place": [0.4836666666666667, 0.6183333333333333]}, {"box": "blue_2", "place": [0.6634, 0.2296]},
    {"box": "blue_3", "place": [0.7372666666666666, 0.2416]}, {"box": "red_5", "place": [0.4212824378196175,
    0.4434053242543517]}, {"box": "red_3", "place": [0.36974591553242153, 0.3496607382255922]}, {"box":
    "red_2", "place": [0.2646638549046515, 0.36970621336048937]}, {"box": "green_1", "place": [0.257,
    0.601]}, {"box": "red_4", "place": [0.25125609211600847, 0.47583958434325613]}, {"box": "green_3",
    "place": [0.37033333333333335, 0.6096666666666667]}, {"box": "blue_6", "place": [0.6727333333333333,
    0.0824]}, {"box": "blue_1", "place": [0.8079333333333333, 0.1656]}, {"box": "blue_4", "place": [0.7465999999999999,
    0.09439999999999998]}]', cost: 16.695645, lower_bound: 15.669215, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 0.5805}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.621, 0.697]
  red_2:
    color: red
    position: [0.364, 0.035]
  red_3:
    color: red
    position: [0.546, 0.347]
  red_4:
    color: red
    position: [0.098, 0.363]
  red_5:
    color: red
    position: [0.914, 0.558]
  blue_1:
    color: blue
    position: [1.171, 0.341]
  blue_2:
    color: blue
    position: [0.406, 0.577]
  blue_3:
    color: blue
    position: [0.79, 0.245]
  blue_4:
    color: blue
    position: [0.888, 0.105]
  blue_5:
    color: blue
    position: [0.209, 0.442]
  blue_6:
    color: blue
    position: [0.285, 0.237]
  green_1:
    color: green
    position: [0.052, 0.208]
  green_2:
    color: green
    position: [0.496, 0.244]
  green_3:
    color: green
    position: [0.058, 0.041]
  green_4:
    color: green
    position: [0.786, 0.136]
bowls:
  bowl_1:
    center: [0.464, 0.134]
    radius: 0.05
  bowl_2:
    center: [0.873, 0.304]
    radius: 0.055
  bowl_3:
    center: [0.652, 0.521]
    radius: 0.069
shapes:
- type: circle
  color: red
  center: [0.331, 0.432]
  radius: 0.091
- type: polygon
  color: blue
  vertices:
  - [0.815, 0.158]
  - [0.709, 0.272]
  - [0.595, 0.166]
  - [0.701, 0.052]
- type: line
  color: green
  start: [0.597, 0.627]
  end: [0.257, 0.601]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 20.1
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.807, 1.193]
