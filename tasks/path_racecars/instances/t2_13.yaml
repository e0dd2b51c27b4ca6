task: path_racecars
id: t2_13
tier: 2
seed: 5300014
reference: {answer: "{\n  \"car_1\": [[1, 1.45, 0], [14.1792, 2.1112, 6.5979], [18.5, 2.1112, 8.7583]]\n\
    }", cost: 8.7583, lower_bound: 8.758202, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.108}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 1.45]
    goal: [18.5, 1.39, 19.5, 2.89]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.825, 5.164]
  - [11.549, 6.669]
  - [10.961, 7.343]
  - [9.237, 5.838]
  obstacle_2:
  - [13.827, 7.43]
  - [13.319, 9.498]
  - [12.54, 9.307]
  - [13.048, 7.239]
  obstacle_3:
  - [14.78, 4.111]
  - [14.409, 5.358]
  - [13.714, 5.151]
  - [14.085, 3.905]
  obstacle_4:
  - [14.502, 0.512]
  - [14.191, 1.808]
  - [13.469, 1.635]
  - [13.78, 0.338]
  obstacle_5:
  - [9.593, 9.031]
  - [8.437, 9.506]
  - [8.259, 9.074]
  - [9.415, 8.599]
clearance: 0.0
separation: 0.6
