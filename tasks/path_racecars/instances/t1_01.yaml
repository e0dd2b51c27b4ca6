task: path_racecars
id: t1_01
tier: 1
seed: 5200005
reference: {answer: "{\n  \"car_1\": [[1, 3.37, 0], [9.6524879, 5.2134148, 4.4233394], [9.6577698, 5.2145401,\
    \ 4.4260396], [9.6684077, 5.216409, 4.43144], [9.679106, 5.2178939, 4.4368404], [9.6844784, 5.2184434,\
    \ 4.4395407], [18.5, 6.12, 8.8702919]]\n}", cost: 8.870291916866902, lower_bound: 8.870289517, bound_method: 'max
    over robots of the exact shortest path of the disk among the obstacles (tangent graph with circular
    arcs, margin and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true, solver: exact,
  seconds: 0.02}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.08
robots:
  car_1:
    start: [1.0, 3.37]
    goal: [18.5, 6.12, 19.5, 7.62]
    radius: 0.3
obstacles:
  obstacle_1:
  - [8.212, 4.324]
  - [9.48, 3.32]
  - [9.715, 4.92]
  obstacle_2:
  - [12.896, 2.205]
  - [14.292, 2.882]
  - [13.976, 3.532]
  - [12.581, 2.854]
  obstacle_3:
  - [14.951, 7.819]
  - [13.98, 8.891]
  - [13.167, 8.155]
  - [14.138, 7.083]
clearance: 0.0
separation: 0.6
