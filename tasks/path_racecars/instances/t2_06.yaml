task: path_racecars
id: t2_06
tier: 2
seed: 5300007
reference: {answer: "{\n  \"car_1\": [[1, 1.24, 0], [7.2812, 2.9989, 3.2615], [7.3389, 3.0132, 3.2913],\
    \ [12.2429, 3.601, 5.7609], [12.3006, 3.6012, 5.7898], [18.5, 3.57, 8.8896]]\n}", cost: 8.8896, lower_bound: 8.870346,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.138}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 1.24]
    goal: [18.5, 2.07, 19.5, 3.57]
    radius: 0.3
obstacles:
  obstacle_1:
  - [12.273, 3.299]
  - [10.327, 2.719]
  - [11.802, 1.324]
  obstacle_2:
  - [6.081, 5.541]
  - [7.815, 6.317]
  - [7.514, 6.989]
  - [5.78, 6.213]
  obstacle_3:
  - [9.24, 1.831]
  - [7.383, 2.713]
  - [6.685, 1.242]
  - [8.543, 0.361]
  obstacle_4:
  - [11.217, 9.574]
  - [10.518, 8.741]
  - [11.094, 7.818]
  - [12.15, 8.082]
  - [12.225, 9.167]
  obstacle_5:
  - [13.682, 6.104]
  - [14.178, 7.502]
  - [13.63, 7.697]
  - [13.134, 6.299]
clearance: 0.0
separation: 0.6
