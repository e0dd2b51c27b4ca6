task: path_racecars
id: t3_16
tier: 3
seed: 5400017
reference: {answer: "{\n  \"car_1\": [[1, 7.4, 0], [10.6418, 4.4158, 5.0466], [11.5878, 4.1878, 5.5332],\
    \ [18.5, 3.22, 9.0231]],\n  \"car_2\": [[1, 5.49, 0], [1, 5.49, 0.45], [11.481, 6.3506, 5.7082], [11.5443,\
    \ 6.3556, 5.74], [18.5, 6.3556, 9.2179]]\n}", cost: 9.2179, lower_bound: 9.020587, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.676}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 7.4]
    goal: [18.5, 1.72, 19.5, 3.22]
    radius: 0.3
  car_2:
    start: [1.0, 5.49]
    goal: [18.5, 5.37, 19.5, 6.87]
    radius: 0.3
obstacles:
  obstacle_1:
  - [12.167, 5.312]
  - [11.536, 6.052]
  - [10.637, 5.681]
  - [10.713, 4.711]
  - [11.659, 4.483]
  obstacle_2:
  - [7.696, 2.797]
  - [5.704, 2.974]
  - [6.547, 1.161]
  obstacle_3:
  - [8.938, 8.583]
  - [8.5, 8.029]
  - [8.891, 7.441]
  - [9.572, 7.631]
  - [9.601, 8.337]
  obstacle_4:
  - [13.415, 0.807]
  - [14.796, 0.97]
  - [14.736, 1.476]
  - [13.356, 1.313]
  obstacle_5:
  - [14.073, 7.492]
  - [13.211, 8.645]
  - [12.453, 8.078]
  - [13.315, 6.925]
clearance: 0.0
separation: 0.6
