task: path_racecars
id: t2_08
tier: 2
seed: 5300009
reference: {answer: "{\n  \"car_1\": [[1, 7.34, 0], [8.0202, 7.7044, 3.5149], [8.0793, 7.6974, 3.5447],\
    \ [12.0757, 6.9596, 5.5767], [12.1333, 6.9584, 5.6056], [18.5, 6.9584, 8.789]]\n}", cost: 8.789, lower_bound: 8.754636,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.253}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 7.34]
    goal: [18.5, 6.21, 19.5, 7.71]
    radius: 0.3
obstacles:
  obstacle_1:
  - [8.326, 5.647]
  - [8.014, 7.401]
  - [6.996, 7.22]
  - [7.309, 5.465]
  obstacle_2:
  - [7.064, 4.063]
  - [6.339, 1.92]
  - [8.557, 2.363]
  obstacle_3:
  - [11.352, 5.374]
  - [11.406, 3.452]
  - [13.044, 4.459]
  obstacle_4:
  - [11.453, 9.303]
  - [12.111, 7.261]
  - [13.551, 8.852]
  obstacle_5:
  - [10.019, 2.07]
  - [9.644, 0.466]
  - [11.22, 0.944]
clearance: 0.0
separation: 0.6
