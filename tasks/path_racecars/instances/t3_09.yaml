task: path_racecars
id: t3_09
tier: 3
seed: 5400010
reference: {answer: "{\n  \"car_1\": [[1, 6.23, 0], [6.089, 5.5013, 2.5705], [10.7489, 5.3426, 4.9019],\
    \ [18.5, 3.9, 8.8441]],\n  \"car_2\": [[1, 3.83, 0], [1, 3.83, 0.3], [7.1294, 5.1691, 3.437], [7.1885,\
    \ 5.1764, 3.4668], [10.6894, 5.3434, 5.2193], [18.5, 5.3434, 9.1246]]\n}", cost: 9.1246, lower_bound: 8.827368,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.311}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.23]
    goal: [18.5, 2.4, 19.5, 3.9]
    radius: 0.3
  car_2:
    start: [1.0, 3.83]
    goal: [18.5, 4.64, 19.5, 6.14]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.523, 6.874]
  - [5.895, 7.551]
  - [6.122, 5.803]
  obstacle_2:
  - [14.129, 2.901]
  - [13.996, 4.355]
  - [12.884, 4.253]
  - [13.016, 2.799]
  obstacle_3:
  - [9.791, 3.162]
  - [11.287, 3.936]
  - [10.715, 5.041]
  - [9.219, 4.268]
  obstacle_4:
  - [8.915, 8.487]
  - [9.428, 6.613]
  - [10.794, 7.994]
  obstacle_5:
  - [7.235, 3.472]
  - [7.699, 4.679]
  - [7.196, 4.873]
  - [6.731, 3.665]
clearance: 0.0
separation: 0.6
