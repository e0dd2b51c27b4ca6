task: path_racecars
id: t2_12
tier: 2
seed: 5300013
reference: {answer: "{\n  \"car_1\": [[1, 6.2, 0], [8.4932, 5.6342, 3.7573], [8.5567, 5.6361, 3.7891],\
    \ [18.5, 6.1, 8.7662]]\n}", cost: 8.7662, lower_bound: 8.750689, bound_method: max over robots of
    the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max,
  proven: false, solver: visibility, seconds: 0.095}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.2]
    goal: [18.5, 6.1, 19.5, 7.6]
    radius: 0.3
obstacles:
  obstacle_1:
  - [11.198, 4.166]
  - [12.801, 2.908]
  - [13.089, 4.925]
  obstacle_2:
  - [7.688, 4.39]
  - [7.053, 3.559]
  - [7.647, 2.698]
  - [8.649, 2.997]
  - [8.675, 4.043]
  obstacle_3:
  - [12.924, 9.242]
  - [11.875, 9.077]
  - [11.707, 8.029]
  - [12.652, 7.545]
  - [13.404, 8.295]
  obstacle_4:
  - [8.786, 7.424]
  - [8.111, 6.779]
  - [8.516, 5.937]
  - [9.441, 6.062]
  - [9.608, 6.981]
  obstacle_5:
  - [6.399, 6.622]
  - [6.749, 8.569]
  - [5.67, 8.762]
  - [5.321, 6.816]
clearance: 0.0
separation: 0.6
