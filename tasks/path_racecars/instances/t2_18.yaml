task: path_racecars
id: t2_18
tier: 2
seed: 5300019
reference: {answer: "{\n  \"car_1\": [[1, 6.94, 0], [18.5, 6.41, 8.7541]]\n}", cost: 8.7541, lower_bound: 8.754012,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.1}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.94]
    goal: [18.5, 4.91, 19.5, 6.41]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.325, 3.042]
  - [10.131, 1.708]
  - [11.34, 1.112]
  - [12.281, 2.077]
  - [11.653, 3.27]
  obstacle_2:
  - [13.459, 9.426]
  - [12.878, 8.713]
  - [13.377, 7.94]
  - [14.266, 8.175]
  - [14.317, 9.094]
  obstacle_3:
  - [9.478, 8.639]
  - [8.376, 9.192]
  - [7.993, 8.43]
  - [9.095, 7.877]
  obstacle_4:
  - [5.824, 5.462]
  - [6.187, 4.16]
  - [7.537, 4.103]
  - [8.009, 5.369]
  - [6.95, 6.209]
  obstacle_5:
  - [6.479, 7.533]
  - [6.561, 8.826]
  - [5.949, 8.865]
  - [5.867, 7.572]
clearance: 0.0
separation: 0.6
