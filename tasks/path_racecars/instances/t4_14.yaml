task: path_racecars
id: t4_14
tier: 4
seed: 5500016
reference: {answer: "{\n  \"car_1\": [[1, 7.25, 0], [7.5625, 6.4156, 3.3077], [7.626, 6.4165, 3.3395],\
    \ [9.3375, 6.689, 4.2061], [9.3967, 6.6945, 4.2359], [9.4559, 6.6883, 4.2657], [13.1636, 5.7758, 6.1749],\
    \ [14.0416, 5.6068, 6.622], [14.1049, 5.6014, 6.6538], [18.5, 5.3, 8.8566]],\n  \"car_2\": [[1, 1.87,\
    \ 0], [18.5, 1.87, 8.75]]\n}", cost: 8.8566, lower_bound: 8.804746, bound_method: max over robots
    of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by
    v_max, proven: false, solver: visibility, seconds: 0.384}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 7.25]
    goal: [18.5, 3.8, 19.5, 5.3]
    radius: 0.3
  car_2:
    start: [1.0, 1.87]
    goal: [18.5, 1.35, 19.5, 2.85]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.567, 8.3]
  - [6.642, 7.984]
  - [6.656, 7.007]
  - [7.59, 6.718]
  - [8.153, 7.517]
  obstacle_2:
  - [12.262, 9.582]
  - [12.032, 7.895]
  - [13.608, 8.539]
  obstacle_3:
  - [10.073, 4.727]
  - [9.395, 6.391]
  - [8.767, 6.135]
  - [9.445, 4.471]
  obstacle_4:
  - [13.111, 6.962]
  - [13.221, 6.074]
  - [14.099, 5.905]
  - [14.531, 6.688]
  - [13.92, 7.341]
  obstacle_5:
  - [5.812, 4.212]
  - [7.196, 2.682]
  - [7.829, 4.645]
  obstacle_6:
  - [12.007, 4.661]
  - [10.397, 3.284]
  - [12.395, 2.579]
clearance: 0.0
separation: 0.6
