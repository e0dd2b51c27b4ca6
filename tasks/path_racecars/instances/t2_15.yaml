task: path_racecars
id: t2_15
tier: 2
seed: 5300016
reference: {answer: "{\n  \"car_1\": [[1, 7.62, 0], [5.5866, 4.7741, 2.6989], [5.6442, 4.7475, 2.7307],\
    \ [5.7061, 4.7335, 2.7625], [10.4849, 4.2174, 5.1658], [10.5422, 4.211, 5.1947], [12.3987, 3.6802,\
    \ 6.1602], [18.5, 2.95, 9.2327]]\n}", cost: 9.2327, lower_bound: 9.127081, bound_method: max over
    robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided
    by v_max, proven: false, solver: visibility, seconds: 0.087}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 7.62]
    goal: [18.5, 1.45, 19.5, 2.95]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.354, 7.183]
  - [11.96, 8.361]
  - [11.365, 9.172]
  - [9.758, 7.994]
  obstacle_2:
  - [5.016, 6.064]
  - [5.742, 5.035]
  - [6.945, 5.408]
  - [6.962, 6.668]
  - [5.769, 7.073]
  obstacle_3:
  - [10.48, 3.914]
  - [8.801, 2.364]
  - [10.983, 1.685]
  obstacle_4:
  - [7.493, 1.811]
  - [6.285, 1.034]
  - [7.562, 0.376]
  obstacle_5:
  - [11.75, 5.118]
  - [12.453, 3.979]
  - [13.753, 4.296]
  - [13.854, 5.63]
  - [12.616, 6.138]
clearance: 0.0
separation: 0.6
