task: path_racecars
id: t2_05
tier: 2
seed: 5300006
reference: {answer: "{\n  \"car_1\": [[1, 7.72, 0], [11.0822, 4.9561, 5.2271], [11.1453, 4.9493, 5.2589],\
    \ [18.5, 4.9493, 8.9363]]\n}", cost: 8.9363, lower_bound: 8.860601, bound_method: max over robots
    of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by
    v_max, proven: false, solver: visibility, seconds: 0.114}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 7.72]
    goal: [18.5, 3.5, 19.5, 5.0]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.922, 7.437]
  - [10.241, 6.263]
  - [11.146, 5.253]
  - [12.387, 5.802]
  - [12.249, 7.152]
  obstacle_2:
  - [13.721, 0.968]
  - [14.915, 2.137]
  - [14.21, 2.858]
  - [13.016, 1.688]
  obstacle_3:
  - [8.61, 8.254]
  - [7.509, 8.477]
  - [6.957, 7.498]
  - [7.717, 6.671]
  - [8.739, 7.138]
  obstacle_4:
  - [7.664, 3.145]
  - [7.115, 2.399]
  - [7.654, 1.646]
  - [8.537, 1.926]
  - [8.543, 2.853]
  obstacle_5:
  - [6.668, 5.193]
  - [5.21, 5.051]
  - [6.062, 3.859]
clearance: 0.0
separation: 0.6
