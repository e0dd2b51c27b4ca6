task: shape_formation
id: t4_08
tier: 4
seed: 7400009
reference: {answer: '[{"box": "red_5", "place": [0.9027669780464899, 0.31208317107347805]}, {"box": "red_2",
    "place": [0.8005325764884808, 0.247203246971888]}, {"box": "red_3", "place": [0.8726546709441151,
    0.4293628640059063]}, {"box": "blue_5", "place": [0.23455269155736747, 0.5614518733088705]}, {"box":
    "blue_6", "place": [0.07643130930591543, 0.5336805127542222]}, {"box": "blue_3", "place": [0.11502044794258517,
    0.5804569999087102]}, {"box": "red_1", "place": [0.7518098401171635, 0.4369657763267075]}, {"box":
    "blue_4", "place": [0.17919905822097137, 0.4109374048728276]}, {"box": "blue_1", "place": [0.2555971746629141,
    0.5048122146184828]}, {"box": "red_4", "place": [0.707235934403751, 0.32438494162202003]}, {"box":
    "blue_2", "place": [0.1194771031019718, 0.42056017091807407]}]', cost: 14.055158, lower_bound: 11.981336,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3104}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.003, 0.767]
  red_2:
    color: red
    position: [1.09, 0.388]
  red_3:
    color: red
    position: [1.033, 0.699]
  red_4:
    color: red
    position: [0.295, 0.545]
  red_5:
    color: red
    position: [1.13, 0.448]
  blue_1:
    color: blue
    position: [0.341, 0.49]
  blue_2:
    color: blue
    position: [0.651, 0.054]
  blue_3:
    color: blue
    position: [0.243, 0.701]
  blue_4:
    color: blue
    position: [0.774, 0.501]
  blue_5:
    color: blue
    position: [0.853, 0.67]
  blue_6:
    color: blue
    position: [0.761, 0.731]
bowls:
  bowl_1:
    center: [0.151, 0.676]
    radius: 0.062
  bowl_2:
    center: [0.595, 0.558]
    radius: 0.043
  bowl_3:
    center: [0.832, 0.145]
    radius: 0.062
shapes:
- type: circle
  color: red
  center: [0.807, 0.35]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.141, 0.364]
  - [0.294, 0.552]
  - [0.055, 0.59]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 16.9
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.834, 1.166]
