task: path_racecars
id: t1_14
tier: 1
seed: 5200015
reference: {answer: "{\n  \"car_1\": [[1, 4.48, 0], [7.8718, 4.4395, 3.436], [7.9346, 4.4484, 3.4678],\
    \ [11.8785, 5.347, 5.4903], [11.9348, 5.3593, 5.5192], [18.5, 6.37, 8.8405]]\n}", cost: 8.8405, lower_bound: 8.836671,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.062}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 4.48]
    goal: [18.5, 6.37, 19.5, 7.87]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.041, 6.053]
  - [6.975, 5.1]
  - [7.861, 4.743]
  - [8.475, 5.475]
  - [7.968, 6.285]
  obstacle_2:
  - [11.971, 5.058]
  - [10.235, 4.109]
  - [11.925, 3.079]
  obstacle_3:
  - [14.658, 8.601]
  - [13.407, 9.056]
  - [13.18, 8.432]
  - [14.431, 7.977]
clearance: 0.0
separation: 0.6
