task: path_racecars
id: t4_12
tier: 4
seed: 5500013
reference: {answer: "{\n  \"car_1\": [[1, 8.31, 0], [12.6378, 9.4768, 5.8481], [12.7012, 9.475, 5.8799],\
    \ [14.2132, 9.273, 6.6427], [14.2749, 9.2581, 6.6745], [18.5, 7.88, 8.8966]],\n  \"car_2\": [[1, 1.18,\
    \ 0], [10.7456, 1.1426, 4.8729], [10.8031, 1.1474, 4.9018], [10.8587, 1.1631, 4.9307], [18.5, 3.65,\
    \ 8.9487]]\n}", cost: 8.9487, lower_bound: 8.837291, bound_method: max over robots of the shortest
    path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false,
  solver: visibility, seconds: 0.359}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 8.31]
    goal: [18.5, 6.38, 19.5, 7.88]
    radius: 0.3
  car_2:
    start: [1.0, 1.18]
    goal: [18.5, 3.65, 19.5, 5.15]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.183, 6.641]
  - [9.158, 5.102]
  - [11.003, 4.984]
  obstacle_2:
  - [10.674, 3.513]
  - [10.749, 1.446]
  - [12.501, 2.545]
  obstacle_3:
  - [14.173, 8.972]
  - [12.661, 9.174]
  - [12.001, 7.798]
  - [13.106, 6.746]
  - [14.449, 7.471]
  obstacle_4:
  - [8.764, 3.669]
  - [6.731, 4.67]
  - [6.881, 2.408]
  obstacle_5:
  - [7.354, 8.529]
  - [6.192, 6.664]
  - [8.388, 6.591]
  obstacle_6:
  - [14.04, 4.535]
  - [13.364, 5.017]
  - [12.696, 4.522]
  - [12.96, 3.735]
  - [13.791, 3.742]
clearance: 0.0
separation: 0.6
