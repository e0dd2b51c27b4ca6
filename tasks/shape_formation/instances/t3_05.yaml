task: shape_formation
id: t3_05
tier: 3
seed: 7300006
reference: {answer: '[{"box": "red_5", "place": [1.050788386879067, 0.34416378154045346]}, {"box": "blue_4",
    "place": [0.6272585426452721, 0.17566004294227083]}, {"box": "blue_3", "place": [0.5991927030158742,
    0.28496927130647576]}, {"box": "blue_5", "place": [0.5319721101251859, 0.11518943407088592]}, {"box":
    "blue_2", "place": [0.44501601653165146, 0.18712577083217397]}, {"box": "red_2", "place": [0.9756075976263237,
    0.40635873936531713]}, {"box": "red_3", "place": [1.0115263760167434, 0.49707921781666725]}, {"box":
    "blue_1", "place": [0.48656062768201636, 0.29205548084819344]}, {"box": "red_4", "place": [1.1089061911491414,
    0.49095259915039047]}, {"box": "red_1", "place": [1.133171448328725, 0.39644566212717164]}]', cost: 13.305351,
  lower_bound: 13.305351, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 12895 expansions)
    from the phase+hungarian+2opt plan, seconds: 121.4706}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.149, 0.452]
  red_2:
    color: red
    position: [0.314, 0.324]
  red_3:
    color: red
    position: [0.765, 0.513]
  red_4:
    color: red
    position: [0.048, 0.716]
  red_5:
    color: red
    position: [0.23, 0.185]
  blue_1:
    color: blue
    position: [0.346, 0.662]
  blue_2:
    color: blue
    position: [0.118, 0.382]
  blue_3:
    color: blue
    position: [0.48, 0.509]
  blue_4:
    color: blue
    position: [0.896, 0.072]
  blue_5:
    color: blue
    position: [0.386, 0.512]
bowls:
  bowl_1:
    center: [0.746, 0.194]
    radius: 0.061
  bowl_2:
    center: [0.323, 0.21]
    radius: 0.049
  bowl_3:
    center: [0.904, 0.569]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [1.056, 0.427]
  radius: 0.083
- type: circle
  color: blue
  center: [0.538, 0.211]
  radius: 0.096
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 16.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.808, 1.192]
