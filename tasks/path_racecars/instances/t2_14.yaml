task: path_racecars
id: t2_14
tier: 2
seed: 5300015
reference: {answer: "{\n  \"car_1\": [[1, 7.27, 0], [13.1434, 5.2341, 6.1565], [13.2068, 5.2322, 6.1883],\
    \ [18.5, 5.2322, 8.8349]]\n}", cost: 8.8349, lower_bound: 8.773903, bound_method: max over robots
    of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by
    v_max, proven: false, solver: visibility, seconds: 0.091}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 7.27]
    goal: [18.5, 4.49, 19.5, 5.99]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.834, 8.11]
  - [8.943, 8.272]
  - [8.827, 6.925]
  - [10.718, 6.764]
  obstacle_2:
  - [8.65, 3.155]
  - [8.106, 2.478]
  - [8.581, 1.752]
  - [9.419, 1.98]
  - [9.461, 2.846]
  obstacle_3:
  - [5.202, 4.558]
  - [5.998, 2.722]
  - [7.19, 4.329]
  obstacle_4:
  - [6.691, 8.694]
  - [5.977, 9.329]
  - [5.153, 8.847]
  - [5.357, 7.913]
  - [6.307, 7.819]
  obstacle_5:
  - [13.225, 6.942]
  - [12.693, 6.253]
  - [13.184, 5.535]
  - [14.019, 5.779]
  - [14.044, 6.649]
clearance: 0.0
separation: 0.6
