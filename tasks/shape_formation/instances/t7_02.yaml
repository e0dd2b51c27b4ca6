task: shape_formation
id: t7_02
tier: 7
seed: 7700003
reference: {answer: '[{"box": "yellow_2", "place": [0.9293333333333333, 0.14633333333333332]}, {"box":
    "yellow_1", "place": [0.87, 0.061]}, {"box": "green_2", "place": [0.5926, 0.11179999999999998]}, {"box":
    "green_1", "place": [0.5995333333333334, 0.20659999999999998]}, {"box": "green_3", "place": [0.4254,
    0.2522]}, {"box": "blue_3", "place": [0.3807970720028887, 0.3408919115817347]}, {"box": "red_5", "place":
    [0.8356665329372475, 0.5366569119712844]}, {"box": "yellow_4", "place": [0.9886666666666667, 0.23166666666666666]},
    {"box": "yellow_3", "place": [1.048, 0.317]}, {"box": "green_6", "place": [0.4745999999999999, 0.07113333333333331]},
    {"box": "blue_6", "place": [0.33509140983848623, 0.39633290766926604]}, {"box": "green_5", "place":
    [0.41846666666666665, 0.15739999999999998]}, {"box": "red_1", "place": [0.9612043669031098, 0.5445550830229906]},
    {"box": "red_3", "place": [0.9924860839900429, 0.6663893271372605]}, {"box": "green_4", "place": [0.5434,
    0.29286666666666666]}, {"box": "blue_4", "place": [0.4661520283584184, 0.42325195718794756]}, {"box":
    "red_4", "place": [0.8862814144103635, 0.7337888599418251]}, {"box": "blue_5", "place": [0.49191302666049963,
    0.49071777748713824]}, {"box": "blue_1", "place": [0.3778465403896175, 0.5232367319064687]}, {"box":
    "blue_2", "place": [0.30655955611657376, 0.5114614402313691]}, {"box": "red_2", "place": [0.7893616017592364,
    0.6536098179266394]}]', cost: 21.367494, lower_bound: 19.715814, bound_method: 'the larger of the
    least f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance
    to its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 3.8043}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.066, 0.072]
  red_2:
    color: red
    position: [0.143, 0.571]
  red_3:
    color: red
    position: [1.158, 0.649]
  red_4:
    color: red
    position: [0.327, 0.718]
  red_5:
    color: red
    position: [0.338, 0.301]
  blue_1:
    color: blue
    position: [0.58, 0.551]
  blue_2:
    color: blue
    position: [0.277, 0.734]
  blue_3:
    color: blue
    position: [0.419, 0.207]
  blue_4:
    color: blue
    position: [0.465, 0.374]
  blue_5:
    color: blue
    position: [0.89, 0.651]
  blue_6:
    color: blue
    position: [0.405, 0.044]
  green_1:
    color: green
    position: [0.642, 0.275]
  green_2:
    color: green
    position: [1.057, 0.215]
  green_3:
    color: green
    position: [0.562, 0.367]
  green_4:
    color: green
    position: [1.007, 0.754]
  green_5:
    color: green
    position: [0.208, 0.183]
  green_6:
    color: green
    position: [1.082, 0.378]
  yellow_1:
    color: yellow
    position: [0.828, 0.069]
  yellow_2:
    color: yellow
    position: [0.595, 0.161]
  yellow_3:
    color: yellow
    position: [1.151, 0.255]
  yellow_4:
    color: yellow
    position: [0.751, 0.29]
bowls:
  bowl_1:
    center: [0.169, 0.284]
    radius: 0.064
  bowl_2:
    center: [0.53, 0.669]
    radius: 0.065
  bowl_3:
    center: [0.752, 0.515]
    radius: 0.062
  bowl_4:
    center: [1.129, 0.085]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.893, 0.627]
  radius: 0.107
- type: polygon
  color: blue
  vertices:
  - [0.298, 0.546]
  - [0.355, 0.316]
  - [0.526, 0.481]
- type: polygon
  color: green
  vertices:
  - [0.628, 0.124]
  - [0.567, 0.301]
  - [0.39, 0.24]
  - [0.451, 0.063]
- type: line
  color: yellow
  start: [0.87, 0.061]
  end: [1.048, 0.317]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.807, 1.193]
