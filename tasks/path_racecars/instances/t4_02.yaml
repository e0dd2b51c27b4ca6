task: path_racecars
id: t4_02
tier: 4
seed: 5500003
reference: {answer: "{\n  \"car_1\": [[1, 1.29, 0], [18.5, 7.4, 9.268]],\n  \"car_2\": [[1, 8.64, 0],\
    \ [1, 8.64, 0.3], [7.4528, 5.6693, 3.8519], [7.5087, 5.6551, 3.8808], [18.5, 4, 9.4385]]\n}", cost: 9.4385,
  lower_bound: 9.267984, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.188}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 1.29]
    goal: [18.5, 7.4, 19.5, 8.9]
    radius: 0.3
  car_2:
    start: [1.0, 8.64]
    goal: [18.5, 2.5, 19.5, 4.0]
    radius: 0.3
obstacles:
  obstacle_1:
  - [12.886, 6.848]
  - [11.352, 6.863]
  - [12.106, 5.527]
  obstacle_2:
  - [7.228, 2.098]
  - [5.855, 1.071]
  - [7.431, 0.396]
  obstacle_3:
  - [11.333, 1.773]
  - [11.68, 0.944]
  - [12.576, 1.018]
  - [12.782, 1.892]
  - [12.015, 2.359]
  obstacle_4:
  - [10.043, 1.174]
  - [9.725, 3.109]
  - [8.557, 2.918]
  - [8.875, 0.983]
  obstacle_5:
  - [8.58, 7.514]
  - [6.717, 7.623]
  - [7.555, 5.955]
  obstacle_6:
  - [14.459, 9.149]
  - [13.632, 8.886]
  - [13.626, 8.018]
  - [14.449, 7.745]
  - [14.964, 8.443]
clearance: 0.0
separation: 0.6
