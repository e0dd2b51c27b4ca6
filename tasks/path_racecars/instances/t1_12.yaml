task: path_racecars
id: t1_12
tier: 1
seed: 5200013
reference: {answer: "{\n  \"car_1\": [[1, 4.27, 0], [18.5, 2.27, 8.807]]\n}", cost: 8.807, lower_bound: 8.806957,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.044}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 4.27]
    goal: [18.5, 0.77, 19.5, 2.27]
    radius: 0.3
obstacles:
  obstacle_1:
  - [13.844, 6.672]
  - [11.953, 7.259]
  - [12.391, 5.327]
  obstacle_2:
  - [8.795, 6.83]
  - [8.811, 6.064]
  - [9.544, 5.843]
  - [9.98, 6.472]
  - [9.518, 7.081]
  obstacle_3:
  - [7.692, 2.925]
  - [7.022, 0.892]
  - [9.118, 1.329]
clearance: 0.0
separation: 0.6
