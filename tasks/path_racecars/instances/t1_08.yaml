task: path_racecars
id: t1_08
tier: 1
seed: 5200009
reference: {answer: "{\n  \"car_1\": [[1, 3.29, 0], [7.108, 3.6011, 3.058], [7.1657, 3.6011, 3.0869],\
    \ [12.1346, 3.4395, 5.5727], [12.1921, 3.4342, 5.6016], [18.5, 2.63, 8.7811]]\n}", cost: 8.7811, lower_bound: 8.774382,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.169}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 3.29]
    goal: [18.5, 1.13, 19.5, 2.63]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.169, 4.67]
  - [11.298, 5.553]
  - [10.757, 6.244]
  - [9.628, 5.362]
  obstacle_2:
  - [12.136, 3.136]
  - [10.962, 1.471]
  - [12.991, 1.286]
  obstacle_3:
  - [7.137, 3.299]
  - [5.93, 2.349]
  - [7.356, 1.778]
clearance: 0.0
separation: 0.6
