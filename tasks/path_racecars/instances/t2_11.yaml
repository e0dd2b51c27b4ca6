task: path_racecars
id: t2_11
tier: 2
seed: 5300012
reference: {answer: "{\n  \"car_1\": [[1, 6.58, 0], [18.5, 6.36, 8.7507]]\n}", cost: 8.7507, lower_bound: 8.750691,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.092}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.58]
    goal: [18.5, 4.86, 19.5, 6.36]
    radius: 0.3
obstacles:
  obstacle_1:
  - [12.932, 7.687]
  - [12.303, 8.309]
  - [11.517, 7.903]
  - [11.66, 7.03]
  - [12.535, 6.896]
  obstacle_2:
  - [12.851, 5.139]
  - [11.624, 3.791]
  - [13.405, 3.403]
  obstacle_3:
  - [6.589, 7.053]
  - [8.358, 7.509]
  - [8.044, 8.728]
  - [6.275, 8.271]
  obstacle_4:
  - [11.619, 2.264]
  - [10.928, 1.358]
  - [11.576, 0.421]
  - [12.668, 0.748]
  - [12.694, 1.887]
  obstacle_5:
  - [9.192, 2.463]
  - [9.311, 3.764]
  - [8.387, 3.848]
  - [8.268, 2.548]
clearance: 0.0
separation: 0.6
