task: path_racecars
id: t1_05
tier: 1
seed: 5200006
reference: {answer: "{\n  \"car_1\": [[1, 2.1, 0], [7.9654, 3.1294, 3.5206], [8.024, 3.1396, 3.5504],\
    \ [18.5, 6.96, 9.1259]]\n}", cost: 9.1259, lower_bound: 9.124903, bound_method: max over robots of
    the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max,
  proven: false, solver: visibility, seconds: 0.288}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 2.1]
    goal: [18.5, 6.96, 19.5, 8.46]
    radius: 0.3
obstacles:
  obstacle_1:
  - [8.703, 4.314]
  - [7.576, 5.285]
  - [6.816, 4.404]
  - [7.943, 3.432]
  obstacle_2:
  - [7.886, 7.932]
  - [8.448, 7.156]
  - [9.359, 7.451]
  - [9.361, 8.409]
  - [8.45, 8.706]
  obstacle_3:
  - [11.731, 2.439]
  - [10.163, 2.777]
  - [10.654, 1.25]
clearance: 0.0
separation: 0.6
