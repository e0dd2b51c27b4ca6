task: path_racecars
id: t3_19
tier: 3
seed: 5400020
reference: {answer: "{\n  \"car_1\": [[1, 3.59, 0], [18.5, 2.3, 8.7738]],\n  \"car_2\": [[1, 7.95, 0],\
    \ [6.6544, 8.6887, 2.8513], [6.7175, 8.6957, 2.8831], [10.4695, 8.5261, 4.7611], [10.5289, 8.5231,\
    \ 4.7909], [18.5, 8.05, 8.7835]]\n}", cost: 8.7835, lower_bound: 8.782299, bound_method: max over
    robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided
    by v_max, proven: false, solver: visibility, seconds: 0.188}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 3.59]
    goal: [18.5, 0.8, 19.5, 2.3]
    radius: 0.3
  car_2:
    start: [1.0, 7.95]
    goal: [18.5, 6.55, 19.5, 8.05]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.594, 7.763]
  - [6.719, 8.392]
  - [5.851, 7.755]
  - [6.189, 6.732]
  - [7.266, 6.737]
  obstacle_2:
  - [11.538, 4.816]
  - [10.959, 3.759]
  - [12.163, 3.787]
  obstacle_3:
  - [7.776, 2.303]
  - [6.077, 1.865]
  - [7.306, 0.612]
  obstacle_4:
  - [10.257, 6.533]
  - [11.063, 7.875]
  - [10.484, 8.223]
  - [9.677, 6.882]
  obstacle_5:
  - [13.723, 5.055]
  - [14.005, 6.419]
  - [13.32, 6.56]
  - [13.039, 5.196]
clearance: 0.0
separation: 0.6
