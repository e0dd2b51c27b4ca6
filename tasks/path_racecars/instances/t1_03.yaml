task: path_racecars
id: t1_03
tier: 1
seed: 5200004
reference: {answer: "{\n  \"car_1\": [[1, 3.67, 0], [18.5, 6.25, 8.8446]]\n}", cost: 8.8446, lower_bound: 8.84458,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.085}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 3.67]
    goal: [18.5, 6.25, 19.5, 7.75]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.173, 6.14]
  - [7.419, 5.364]
  - [8.232, 5.358]
  - [8.49, 6.13]
  - [7.835, 6.613]
  obstacle_2:
  - [13.531, 1.743]
  - [12.663, 1.608]
  - [12.523, 0.74]
  - [13.305, 0.339]
  - [13.928, 0.959]
  obstacle_3:
  - [7.984, 2.07]
  - [6.768, 3.889]
  - [6.114, 3.452]
  - [7.33, 1.633]
clearance: 0.0
separation: 0.6
