task: path_racecars
id: t1_16
tier: 1
seed: 5200028
reference: {answer: "{\n  \"car_1\": [[1, 7.86, 0], [6.0811025, 7.77704, 2.5408899], [6.0822846, 7.7770207,\
    \ 2.541481], [6.0834669, 7.7770107, 2.5420722], [6.0847334, 7.777, 2.5427054], [6.086, 7.777, 2.5433387],\
    \ [6.0879347, 7.777, 2.5443061], [6.0898693, 7.777025, 2.5452735], [6.0898884, 7.7770252, 2.5452831],\
    \ [6.0899075, 7.7770254, 2.5452927], [7.0879075, 7.7900254, 3.0443349], [7.0880562, 7.7900274, 3.0444093],\
    \ [7.088205, 7.7900295, 3.0444837], [18.5, 7.95, 8.7509417]]\n}", cost: 8.750941885938031, lower_bound: 8.75094118,
  bound_method: 'max over robots of the exact shortest path of the disk among the obstacles (tangent graph
    with circular arcs, margin and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true,
  solver: exact, seconds: 0.024}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 10.93
robots:
  car_1:
    start: [1.0, 7.86]
    goal: [18.5, 7.95, 19.5, 9.45]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.739, 1.904]
  - [8.749, 0.893]
  - [9.119, 2.274]
  obstacle_2:
  - [6.565, 9.618]
  - [5.766, 9.022]
  - [6.086, 8.077]
  - [7.084, 8.09]
  - [7.38, 9.043]
  obstacle_3:
  - [13.813, 5.807]
  - [14.187, 7.212]
  - [13.426, 7.415]
  - [13.053, 6.009]
clearance: 0.0
separation: 0.6
