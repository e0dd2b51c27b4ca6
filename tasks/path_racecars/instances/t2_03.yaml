task: path_racecars
id: t2_03
tier: 2
seed: 5300004
reference: {answer: "{\n  \"car_1\": [[1, 1.77, 0], [18.5, 7.81, 9.2566]]\n}", cost: 9.2566, lower_bound: 9.256506,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.207}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 1.77]
    goal: [18.5, 7.81, 19.5, 9.31]
    radius: 0.3
obstacles:
  obstacle_1:
  - [12.204, 3.546]
  - [10.09, 4.154]
  - [10.621, 2.019]
  obstacle_2:
  - [7.168, 6.3]
  - [6.39, 6.195]
  - [6.249, 5.423]
  - [6.94, 5.05]
  - [7.508, 5.592]
  obstacle_3:
  - [6.096, 3.125]
  - [5.252, 2.776]
  - [5.323, 1.865]
  - [6.211, 1.651]
  - [6.689, 2.43]
  obstacle_4:
  - [12.389, 7.684]
  - [13.779, 8.762]
  - [13.114, 9.619]
  - [11.724, 8.541]
  obstacle_5:
  - [8.285, 8.908]
  - [7.089, 9.46]
  - [6.716, 8.652]
  - [7.913, 8.1]
clearance: 0.0
separation: 0.6
