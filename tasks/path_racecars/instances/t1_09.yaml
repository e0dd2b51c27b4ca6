task: path_racecars
id: t1_09
tier: 1
seed: 5200010
reference: {answer: "{\n  \"car_1\": [[1, 6.06, 0], [12.1866, 7.7307, 5.6554], [12.2496, 7.7377, 5.6871],\
    \ [18.5, 7.7377, 8.8123]]\n}", cost: 8.8123, lower_bound: 8.793327, bound_method: max over robots
    of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by
    v_max, proven: false, solver: visibility, seconds: 0.24}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.06]
    goal: [18.5, 7.67, 19.5, 9.17]
    radius: 0.3
obstacles:
  obstacle_1:
  - [5.256, 5.863]
  - [5.777, 4.552]
  - [6.652, 5.659]
  obstacle_2:
  - [7.912, 2.273]
  - [9.343, 3.49]
  - [8.511, 4.468]
  - [7.08, 3.25]
  obstacle_3:
  - [11.435, 6.836]
  - [11.752, 5.874]
  - [12.764, 5.879]
  - [13.073, 6.843]
  - [12.251, 7.434]
clearance: 0.0
separation: 0.6
