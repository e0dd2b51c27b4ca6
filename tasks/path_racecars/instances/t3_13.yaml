task: path_racecars
id: t3_13
tier: 3
seed: 5400014
reference: {answer: "{\n  \"car_1\": [[1, 3.49, 0], [14.1688, 3.4516, 6.5845], [14.2321, 3.4464, 6.6163],\
    \ [18.5, 2.98, 8.763]],\n  \"car_2\": [[1, 5.46, 0], [12.2559, 7.5684, 5.7259], [12.3136, 7.5696,\
    \ 5.7548], [18.5, 7.5696, 8.848]]\n}", cost: 8.848, lower_bound: 8.812565, bound_method: max over
    robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided
    by v_max, proven: false, solver: visibility, seconds: 0.26}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 3.49]
    goal: [18.5, 1.48, 19.5, 2.98]
    radius: 0.3
  car_2:
    start: [1.0, 5.46]
    goal: [18.5, 7.24, 19.5, 8.74]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.946, 6.538]
  - [12.25, 5.738]
  - [12.291, 7.267]
  obstacle_2:
  - [7.743, 6.388]
  - [7.07, 5.893]
  - [7.332, 5.1]
  - [8.168, 5.104]
  - [8.422, 5.9]
  obstacle_3:
  - [11.393, 2.19]
  - [10.132, 2.526]
  - [10.471, 1.266]
  obstacle_4:
  - [6.8, 8.464]
  - [5.055, 8.276]
  - [6.09, 6.859]
  obstacle_5:
  - [13.269, 2.718]
  - [13.398, 1.722]
  - [14.384, 1.537]
  - [14.865, 2.418]
  - [14.176, 3.148]
clearance: 0.0
separation: 0.6
