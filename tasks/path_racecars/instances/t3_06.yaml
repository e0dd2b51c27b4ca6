task: path_racecars
id: t3_06
tier: 3
seed: 5400007
reference: {answer: "{\n  \"car_1\": [[1, 6, 0], [10.5513, 5.5917, 4.7801], [18.5, 5.5917, 8.7545]],\n\
    \  \"car_2\": [[1, 3.1, 0], [6.0134, 1.9983, 2.5666], [6.071, 1.9947, 2.5955], [11.7142, 1.6606, 5.4221],\
    \ [18.5, 1.6606, 8.815]]\n}", cost: 8.815, lower_bound: 8.809439, bound_method: max over robots of
    the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max,
  proven: false, solver: visibility, seconds: 0.24}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.0]
    goal: [18.5, 4.56, 19.5, 6.06]
    radius: 0.3
  car_2:
    start: [1.0, 3.1]
    goal: [18.5, 0.88, 19.5, 2.38]
    radius: 0.3
obstacles:
  obstacle_1:
  - [8.553, 7.333]
  - [7.645, 8.235]
  - [6.506, 7.65]
  - [6.711, 6.387]
  - [7.975, 6.191]
  obstacle_2:
  - [7.809, 3.504]
  - [5.89, 4.415]
  - [6.061, 2.298]
  obstacle_3:
  - [10.728, 4.026]
  - [9.327, 4.407]
  - [9.698, 3.003]
  obstacle_4:
  - [11.719, 1.964]
  - [13.603, 3.18]
  - [13.129, 3.914]
  - [11.245, 2.698]
  obstacle_5:
  - [12.125, 6.062]
  - [11.889, 8.251]
  - [10.341, 8.083]
  - [10.578, 5.894]
clearance: 0.0
separation: 0.6
