task: path_racecars
id: t1_16
tier: 1
seed: 5200017
reference: {answer: "{\n  \"car_1\": [[1, 3.91, 0], [18.5, 5.11, 8.7706]]\n}", cost: 8.7706, lower_bound: 8.770547,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.032}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 3.91]
    goal: [18.5, 5.11, 19.5, 6.61]
    radius: 0.3
obstacles:
  obstacle_1:
  - [11.853, 6.122]
  - [10.853, 7.79]
  - [9.691, 7.093]
  - [10.691, 5.425]
  obstacle_2:
  - [11.066, 1.819]
  - [12.647, 2.032]
  - [12.498, 3.128]
  - [10.918, 2.914]
  obstacle_3:
  - [7.841, 7.447]
  - [6.871, 8.71]
  - [6.029, 8.063]
  - [7.0, 6.8]
clearance: 0.0
separation: 0.6
