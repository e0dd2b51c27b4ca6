task: path_racecars
id: t2_10
tier: 2
seed: 5300014
reference: {answer: "{\n  \"car_1\": [[1, 1.45, 0], [14.1760454, 2.107627, 6.5962233], [14.183518, 2.108,\
    \ 6.5999642], [14.191, 2.108, 6.6037052], [18.5, 2.108, 8.7582052]]\n}", cost: 8.758205251742538,
  lower_bound: 8.758203145, bound_method: 'max over robots of the exact shortest path of the disk among
    the obstacles (tangent graph with circular arcs, margin and goal widened by the validator''s 1e-6
    m slack) over v_max', proven: true, solver: exact, seconds: 0.063}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 10.94
robots:
  car_1:
    start: [1.0, 1.45]
    goal: [18.5, 1.39, 19.5, 2.89]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.825, 5.164]
  - [11.549, 6.669]
  - [10.961, 7.343]
  - [9.237, 5.838]
  obstacle_2:
  - [13.827, 7.43]
  - [13.319, 9.498]
  - [12.54, 9.307]
  - [13.048, 7.239]
  obstacle_3:
  - [14.78, 4.111]
  - [14.409, 5.358]
  - [13.714, 5.151]
  - [14.085, 3.905]
  obstacle_4:
  - [14.502, 0.512]
  - [14.191, 1.808]
  - [13.469, 1.635]
  - [13.78, 0.338]
  obstacle_5:
  - [9.593, 9.031]
  - [8.437, 9.506]
  - [8.259, 9.074]
  - [9.415, 8.599]
clearance: 0.0
separation: 0.6
