task: path_racecars
id: t1_06
tier: 1
seed: 5200010
reference: {answer: "{\n  \"car_1\": [[1, 6.06, 0], [12.2067644, 7.7307208, 5.6653084], [12.211156, 7.7313755,\
    \ 5.6675284], [12.2199739, 7.7324244, 5.6719685], [12.2288191, 7.7332118, 5.6764086], [12.2376837,\
    \ 7.7337372, 5.6808486], [12.2465599, 7.734, 5.6852887], [12.251, 7.734, 5.6875087], [18.5, 7.734,\
    \ 8.8120087]]\n}", cost: 8.81200877298895, lower_bound: 8.812006548, bound_method: 'max over robots
    of the exact shortest path of the disk among the obstacles (tangent graph with circular arcs, margin
    and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true, solver: exact, seconds: 0.034}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.01
robots:
  car_1:
    start: [1.0, 6.06]
    goal: [18.5, 7.67, 19.5, 9.17]
    radius: 0.3
obstacles:
  obstacle_1:
  - [5.256, 5.863]
  - [5.777, 4.552]
  - [6.652, 5.659]
  obstacle_2:
  - [7.912, 2.273]
  - [9.343, 3.49]
  - [8.511, 4.468]
  - [7.08, 3.25]
  obstacle_3:
  - [11.435, 6.836]
  - [11.752, 5.874]
  - [12.764, 5.879]
  - [13.073, 6.843]
  - [12.251, 7.434]
clearance: 0.0
separation: 0.6
