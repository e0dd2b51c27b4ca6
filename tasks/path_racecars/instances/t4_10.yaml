task: path_racecars
id: t4_10
tier: 4
seed: 5500011
reference: {answer: "{\n  \"car_1\": [[1, 3.23, 0], [8.6573, 5.072, 3.9379], [8.72, 5.0822, 3.9697], [18.5,\
    \ 6.18, 8.8905]],\n  \"car_2\": [[1, 7.18, 0], [1, 7.18, 0.4], [18.5, 4.94, 9.2214]]\n}", cost: 9.2214,
  lower_bound: 8.890078, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.294}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 3.23]
    goal: [18.5, 6.18, 19.5, 7.68]
    radius: 0.3
  car_2:
    start: [1.0, 7.18]
    goal: [18.5, 3.44, 19.5, 4.94]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.526, 3.996]
  - [8.737, 4.779]
  - [7.749, 4.271]
  - [7.927, 3.173]
  - [9.025, 3.004]
  obstacle_2:
  - [12.409, 4.851]
  - [12.149, 2.559]
  - [14.264, 3.48]
  obstacle_3:
  - [11.34, 8.281]
  - [9.148, 9.302]
  - [9.36, 6.893]
  obstacle_4:
  - [6.642, 0.389]
  - [7.504, 1.846]
  - [6.564, 2.402]
  - [5.702, 0.945]
  obstacle_5:
  - [12.62, 8.637]
  - [12.964, 7.491]
  - [14.16, 7.464]
  - [14.555, 8.593]
  - [13.603, 9.318]
  obstacle_6:
  - [7.285, 7.093]
  - [7.046, 8.822]
  - [5.835, 8.654]
  - [6.073, 6.926]
clearance: 0.0
separation: 0.6
