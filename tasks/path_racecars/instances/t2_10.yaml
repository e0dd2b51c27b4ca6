task: path_racecars
id: t2_10
tier: 2
seed: 5300011
reference: {answer: "{\n  \"car_1\": [[1, 5.15, 0], [9.407, 3.0773, 4.3294], [9.4697, 3.0669, 4.3612],\
    \ [18.5, 2.67, 8.8808]]\n}", cost: 8.8808, lower_bound: 8.867329, bound_method: max over robots of
    the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max,
  proven: false, solver: visibility, seconds: 0.14}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 5.15]
    goal: [18.5, 1.17, 19.5, 2.67]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.411, 7.067]
  - [10.661, 8.632]
  - [9.579, 8.805]
  - [9.329, 7.239]
  obstacle_2:
  - [9.41, 5.142]
  - [8.805, 4.228]
  - [9.488, 3.37]
  - [10.515, 3.755]
  - [10.466, 4.85]
  obstacle_3:
  - [14.715, 9.351]
  - [13.382, 8.886]
  - [14.451, 7.964]
  obstacle_4:
  - [6.449, 1.962]
  - [6.315, 3.415]
  - [5.218, 3.313]
  - [5.353, 1.861]
  obstacle_5:
  - [14.359, 4.954]
  - [13.056, 4.816]
  - [13.827, 3.757]
clearance: 0.0
separation: 0.6
