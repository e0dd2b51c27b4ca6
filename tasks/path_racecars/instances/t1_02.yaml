task: path_racecars
id: t1_02
tier: 1
seed: 5200003
reference: {answer: "{\n  \"car_1\": [[1, 6.73, 0], [13.2372, 4.5977, 6.2108], [13.3003, 4.5913, 6.2426],\
    \ [18.5, 4.5913, 8.8425]]\n}", cost: 8.8425, lower_bound: 8.7877, bound_method: max over robots of
    the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max,
  proven: false, solver: visibility, seconds: 0.242}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.73]
    goal: [18.5, 3.61, 19.5, 5.11]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.151, 1.857]
  - [10.418, 0.757]
  - [11.546, 0.672]
  - [11.976, 1.719]
  - [11.114, 2.451]
  obstacle_2:
  - [7.95, 7.517]
  - [9.741, 6.293]
  - [9.906, 8.455]
  obstacle_3:
  - [13.802, 6.463]
  - [12.784, 6.459]
  - [12.473, 5.489]
  - [13.299, 4.895]
  - [14.12, 5.496]
clearance: 0.0
separation: 0.6
