task: path_racecars
id: t1_07
tier: 1
seed: 5200008
reference: {answer: "{\n  \"car_1\": [[1, 6.85, 0], [7.6025, 7.6397, 3.3248], [7.6619, 7.6419, 3.3546],\
    \ [10.7418, 7.4553, 4.8974], [10.8053, 7.4569, 4.9292], [18.5, 8.19, 8.794]]\n}", cost: 8.794, lower_bound: 8.780356,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.121}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.85]
    goal: [18.5, 8.19, 19.5, 9.69]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.274, 6.541]
  - [7.643, 7.339]
  - [7.347, 6.734]
  - [8.978, 5.936]
  obstacle_2:
  - [6.493, 2.366]
  - [6.342, 4.029]
  - [5.521, 3.954]
  - [5.673, 2.292]
  obstacle_3:
  - [10.152, 9.051]
  - [9.989, 8.181]
  - [10.766, 7.758]
  - [11.408, 8.366]
  - [11.029, 9.165]
clearance: 0.0
separation: 0.6
