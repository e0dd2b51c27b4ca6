task: path_racecars
id: t2_16
tier: 2
seed: 5300017
reference: {answer: "{\n  \"car_1\": [[1, 1.82, 0], [18.5, 4.09, 8.8234]]\n}", cost: 8.8234, lower_bound: 8.823306,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.139}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 1.82]
    goal: [18.5, 4.09, 19.5, 5.59]
    radius: 0.3
obstacles:
  obstacle_1:
  - [12.752, 8.926]
  - [11.978, 8.45]
  - [12.192, 7.567]
  - [13.098, 7.497]
  - [13.444, 8.337]
  obstacle_2:
  - [10.726, 2.748]
  - [9.994, 1.975]
  - [10.503, 1.039]
  - [11.55, 1.234]
  - [11.688, 2.29]
  obstacle_3:
  - [5.567, 5.086]
  - [5.33, 3.074]
  - [7.191, 3.875]
  obstacle_4:
  - [6.944, 6.054]
  - [8.303, 7.234]
  - [7.514, 8.142]
  - [6.155, 6.962]
  obstacle_5:
  - [6.714, 2.023]
  - [6.929, 0.75]
  - [7.924, 1.573]
clearance: 0.0
separation: 0.6
