task: path_racecars
id: t3_03
tier: 3
seed: 5400004
reference: {answer: "{\n  \"car_1\": [[1, 1.63, 0], [10.6147, 0.8008, 4.8252], [11.3947, 0.7588, 5.2158],\
    \ [18.5, 0.7588, 8.7685]],\n  \"car_2\": [[1, 7.52, 0], [8.0179, 7.0155, 3.5181], [8.0813, 7.0146,\
    \ 3.5499], [11.9928, 7.0764, 5.5059], [18.5, 7.63, 8.7713]]\n}", cost: 8.7713, lower_bound: 8.767818,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.252}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 1.63]
    goal: [18.5, 0.65, 19.5, 2.15]
    radius: 0.3
  car_2:
    start: [1.0, 7.52]
    goal: [18.5, 7.63, 19.5, 9.13]
    radius: 0.3
obstacles:
  obstacle_1:
  - [8.405, 2.619]
  - [9.577, 3.097]
  - [9.266, 3.859]
  - [8.094, 3.38]
  obstacle_2:
  - [11.086, 2.282]
  - [10.43, 1.858]
  - [10.631, 1.104]
  - [11.411, 1.062]
  - [11.692, 1.79]
  obstacle_3:
  - [14.401, 3.426]
  - [13.852, 5.286]
  - [12.509, 4.89]
  - [13.058, 3.03]
  obstacle_4:
  - [12.204, 8.227]
  - [10.494, 8.721]
  - [10.249, 7.872]
  - [11.959, 7.378]
  obstacle_5:
  - [6.388, 8.861]
  - [6.66, 7.484]
  - [8.054, 7.317]
  - [8.644, 8.591]
  - [7.614, 9.546]
clearance: 0.0
separation: 0.6
