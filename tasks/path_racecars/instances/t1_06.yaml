task: path_racecars
id: t1_06
tier: 1
seed: 5200007
reference: {answer: "{\n  \"car_1\": [[1, 1.53, 0], [12.4341, 3.004, 5.7644], [18.5, 3.84, 8.8261]]\n}",
  cost: 8.8261, lower_bound: 8.825962, bound_method: max over robots of the shortest path among inscribed
    inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.559}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 1.53]
    goal: [18.5, 3.84, 19.5, 5.34]
    radius: 0.3
obstacles:
  obstacle_1:
  - [6.972, 6.128]
  - [5.592, 6.863]
  - [5.646, 5.301]
  obstacle_2:
  - [10.656, 4.414]
  - [11.133, 3.222]
  - [12.414, 3.307]
  - [12.729, 4.552]
  - [11.642, 5.236]
  obstacle_3:
  - [7.602, 8.729]
  - [8.937, 7.071]
  - [9.706, 9.056]
clearance: 0.0
separation: 0.6
