task: path_racecars
id: t3_15
tier: 3
seed: 5400016
reference: {answer: "{\n  \"car_1\": [[1, 8.47, 0], [6.1733, 8.7224, 2.5898], [18.5, 7.76, 8.772]],\n\
    \  \"car_2\": [[1, 1.47, 0], [9.7274, 1.5565, 4.364], [9.7866, 1.5619, 4.3938], [13.1762, 2.474, 6.1489],\
    \ [18.5, 2.95, 8.8215]]\n}", cost: 8.8215, lower_bound: 8.804951, bound_method: max over robots of
    the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max,
  proven: false, solver: visibility, seconds: 0.227}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 8.47]
    goal: [18.5, 6.26, 19.5, 7.76]
    radius: 0.3
  car_2:
    start: [1.0, 1.47]
    goal: [18.5, 2.95, 19.5, 4.45]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.73, 1.86]
  - [10.207, 4.15]
  - [8.452, 4.516]
  - [7.974, 2.225]
  obstacle_2:
  - [12.398, 4.447]
  - [11.685, 4.351]
  - [11.556, 3.643]
  - [12.189, 3.302]
  - [12.709, 3.799]
  obstacle_3:
  - [11.538, 7.744]
  - [10.177, 7.788]
  - [9.715, 6.508]
  - [10.79, 5.672]
  - [11.917, 6.436]
  obstacle_4:
  - [6.477, 6.783]
  - [6.17, 8.419]
  - [5.243, 8.245]
  - [5.55, 6.609]
  obstacle_5:
  - [14.632, 1.582]
  - [13.228, 2.175]
  - [13.416, 0.662]
clearance: 0.0
separation: 0.6
