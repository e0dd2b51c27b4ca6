task: path_racecars
id: t2_07
tier: 2
seed: 5300008
reference: {answer: "{\n  \"car_1\": [[1, 8.07, 0], [18.5, 4.69, 8.9118]]\n}", cost: 8.9118, lower_bound: 8.911711,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.127}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 8.07]
    goal: [18.5, 3.19, 19.5, 4.69]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.101, 8.158]
  - [9.381, 8.781]
  - [8.565, 8.29]
  - [8.781, 7.362]
  - [9.73, 7.28]
  obstacle_2:
  - [13.478, 1.428]
  - [13.904, 3.05]
  - [13.327, 3.202]
  - [12.9, 1.58]
  obstacle_3:
  - [8.388, 2.624]
  - [7.68, 1.825]
  - [8.221, 0.904]
  - [9.264, 1.135]
  - [9.367, 2.198]
  obstacle_4:
  - [14.19, 8.651]
  - [12.619, 9.403]
  - [12.753, 7.666]
  obstacle_5:
  - [7.171, 5.104]
  - [6.443, 4.842]
  - [6.467, 4.068]
  - [7.211, 3.852]
  - [7.646, 4.492]
clearance: 0.0
separation: 0.6
