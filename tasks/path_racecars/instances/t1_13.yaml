task: path_racecars
id: t1_13
tier: 1
seed: 5200014
reference: {answer: "{\n  \"car_1\": [[1, 8.64, 0], [6.9198, 5.0053, 3.4733], [6.9754, 4.9842, 3.5031],\
    \ [18.5, 2.31, 9.4185]]\n}", cost: 9.4185, lower_bound: 9.389056, bound_method: max over robots of
    the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max,
  proven: false, solver: visibility, seconds: 0.088}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 8.64]
    goal: [18.5, 0.81, 19.5, 2.31]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.842, 5.962]
  - [6.432, 7.581]
  - [5.645, 6.897]
  - [7.055, 5.277]
  obstacle_2:
  - [7.174, 3.178]
  - [5.72, 2.971]
  - [6.626, 1.816]
  obstacle_3:
  - [9.815, 6.394]
  - [9.821, 5.396]
  - [10.771, 5.093]
  - [11.353, 5.904]
  - [10.762, 6.708]
clearance: 0.0
separation: 0.6
