task: path_racecars
id: t1_00
tier: 1
seed: 5200001
reference: {answer: "{\n  \"car_1\": [[1, 8.29, 0], [18.5, 8.29, 8.75]]\n}", cost: 8.75, lower_bound: 8.75,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: true, solver: visibility, seconds: 0.322}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 8.29]
    goal: [18.5, 7.42, 19.5, 8.92]
    radius: 0.3
obstacles:
  obstacle_1:
  - [12.701, 6.09]
  - [12.913, 4.59]
  - [14.106, 5.523]
  obstacle_2:
  - [6.949, 1.927]
  - [6.949, 0.67]
  - [8.038, 1.299]
  obstacle_3:
  - [10.005, 3.966]
  - [8.861, 4.714]
  - [8.395, 4.002]
  - [9.539, 3.253]
clearance: 0.0
separation: 0.6
