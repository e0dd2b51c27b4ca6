task: path_racecars
id: t2_09
tier: 2
seed: 5300010
reference: {answer: "{\n  \"car_1\": [[1, 3.67, 0], [6.487, 3.8321, 2.7447], [6.5446, 3.8321, 2.7736],\
    \ [6.6013, 3.8212, 2.8025], [10.0944, 2.8864, 4.6106], [10.1572, 2.8767, 4.6424], [18.5, 2.8767, 8.8138]]\n\
    }", cost: 8.8138, lower_bound: 8.755522, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.125}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 3.67]
    goal: [18.5, 1.87, 19.5, 3.37]
    radius: 0.3
obstacles:
  obstacle_1:
  - [11.371, 5.04]
  - [10.049, 5.389]
  - [9.308, 4.24]
  - [10.172, 3.18]
  - [11.447, 3.675]
  obstacle_2:
  - [6.636, 9.642]
  - [5.819, 9.36]
  - [5.835, 8.495]
  - [6.662, 8.244]
  - [7.157, 8.952]
  obstacle_3:
  - [14.271, 6.021]
  - [14.36, 7.453]
  - [13.474, 7.508]
  - [13.384, 6.077]
  obstacle_4:
  - [6.516, 3.53]
  - [5.325, 1.464]
  - [7.71, 1.465]
  obstacle_5:
  - [5.165, 6.976]
  - [5.747, 5.704]
  - [6.557, 6.844]
clearance: 0.0
separation: 0.6
