task: path_racecars
id: t4_11
tier: 4
seed: 5500012
reference: {answer: "{\n  \"car_1\": [[1, 8.53, 0], [5.5305, 8.2552, 2.2695], [6.2675, 8.1882, 2.6396],\
    \ [6.3259, 8.177, 2.6694], [8.9561, 7.6015, 4.0157], [18.5, 5.18, 8.9389]],\n  \"car_2\": [[1, 5.47,\
    \ 0], [6.9792, 4.8115, 3.0077], [7.0421, 4.8025, 3.0395], [18.5, 2.33, 8.9004]]\n}", cost: 8.9389,
  lower_bound: 8.933666, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.289}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 8.53]
    goal: [18.5, 3.68, 19.5, 5.18]
    radius: 0.3
  car_2:
    start: [1.0, 5.47]
    goal: [18.5, 0.83, 19.5, 2.33]
    radius: 0.3
obstacles:
  obstacle_1:
  - [11.013, 6.152]
  - [8.865, 7.312]
  - [8.934, 4.872]
  obstacle_2:
  - [10.273, 1.957]
  - [9.183, 2.633]
  - [8.203, 1.805]
  - [8.688, 0.617]
  - [9.967, 0.711]
  obstacle_3:
  - [12.604, 4.024]
  - [13.905, 5.357]
  - [13.245, 6.001]
  - [11.944, 4.668]
  obstacle_4:
  - [5.753, 4.553]
  - [5.334, 3.412]
  - [6.29, 2.661]
  - [7.3, 3.338]
  - [6.968, 4.508]
  obstacle_5:
  - [6.109, 6.461]
  - [6.24, 7.886]
  - [5.503, 7.953]
  - [5.373, 6.528]
  obstacle_6:
  - [11.574, 9.432]
  - [10.843, 8.895]
  - [11.127, 8.034]
  - [12.034, 8.039]
  - [12.31, 8.903]
clearance: 0.0
separation: 0.6
