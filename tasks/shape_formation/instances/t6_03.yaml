task: shape_formation
id: t6_03
tier: 6
seed: 7600004
reference: {answer: '[{"box": "red_3", "place": [0.6656430070568795, 0.5181127816646274]}, {"box": "blue_3",
    "place": [0.3258387905499175, 0.4826417165834317]}, {"box": "green_5", "place": [0.7686666666666666,
    0.43233333333333335]}, {"box": "green_6", "place": [0.9246666666666666, 0.4336666666666667]}, {"box":
    "blue_4", "place": [0.4326300595579314, 0.5337481014155839]}, {"box": "green_4", "place": [0.846,
    0.511]}, {"box": "blue_1", "place": [0.32703529136954645, 0.6228280480389607]}, {"box": "green_1",
    "place": [0.7693333333333333, 0.35433333333333333]}, {"box": "green_3", "place": [0.9253333333333333,
    0.3556666666666667]}, {"box": "red_2", "place": [0.6925394367017191, 0.6228674588469904]}, {"box":
    "blue_6", "place": [0.2295506902117743, 0.689403831379645]}, {"box": "blue_5", "place": [0.20505759232951712,
    0.553442145176095]}, {"box": "blue_2", "place": [0.1959187786648778, 0.4356706353634558]}, {"box":
    "red_5", "place": [0.5178903491761659, 0.6118794696191666]}, {"box": "red_4", "place": [0.5577039348619323,
    0.5113218308538146]}, {"box": "green_2", "place": [0.848, 0.277]}, {"box": "red_1", "place": [0.6012232722033032,
    0.680818459015401]}]', cost: 20.890357, lower_bound: 19.086249, bound_method: 'the larger of the least
    f-value left open by A* after 200000 expansions and: each box moved once (2 handling + distance to
    its outline / v_max), home to the nearest box, the least start-to-outline distance per later empty
    leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan,
  seconds: 0.9653}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.136, 0.039]
  red_2:
    color: red
    position: [1.052, 0.15]
  red_3:
    color: red
    position: [1.056, 0.048]
  red_4:
    color: red
    position: [0.344, 0.362]
  red_5:
    color: red
    position: [0.033, 0.372]
  blue_1:
    color: blue
    position: [1.08, 0.543]
  blue_2:
    color: blue
    position: [0.153, 0.343]
  blue_3:
    color: blue
    position: [0.699, 0.363]
  blue_4:
    color: blue
    position: [1.016, 0.399]
  blue_5:
    color: blue
    position: [0.247, 0.617]
  blue_6:
    color: blue
    position: [0.955, 0.733]
  green_1:
    color: green
    position: [0.082, 0.637]
  green_2:
    color: green
    position: [0.414, 0.288]
  green_3:
    color: green
    position: [0.996, 0.179]
  green_4:
    color: green
    position: [0.331, 0.63]
  green_5:
    color: green
    position: [0.179, 0.612]
  green_6:
    color: green
    position: [0.809, 0.735]
bowls:
  bowl_1:
    center: [0.911, 0.658]
    radius: 0.052
  bowl_2:
    center: [0.094, 0.24]
    radius: 0.045
  bowl_3:
    center: [0.74, 0.178]
    radius: 0.068
  bowl_4:
    center: [0.681, 0.732]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.607, 0.589]
  radius: 0.092
- type: polygon
  color: blue
  vertices:
  - [0.232, 0.703]
  - [0.183, 0.431]
  - [0.443, 0.525]
- type: polygon
  color: green
  vertices:
  - [0.964, 0.395]
  - [0.846, 0.511]
  - [0.73, 0.393]
  - [0.848, 0.277]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.1
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.818, 1.182]
