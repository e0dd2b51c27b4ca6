task: path_racecars
id: t3_11
tier: 3
seed: 5400012
reference: {answer: "{\n  \"car_1\": [[1, 6.55, 0], [18.5, 3.56, 8.876797]],\n  \"car_2\": [[1, 1.34,\
    \ 0], [1, 1.34, 0.14], [18.5, 6.74, 9.2971011]]\n}", cost: 9.2971011, lower_bound: 9.157100444, bound_method: 'max
    over robots of the exact shortest path of the disk among the obstacles (tangent graph with circular
    arcs, margin and goal widened by the validator''s 1e-6 m slack) over v_max', proven: false, solver: exact,
  seconds: 0.085}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.44
robots:
  car_1:
    start: [1.0, 6.55]
    goal: [18.5, 2.06, 19.5, 3.56]
    radius: 0.3
  car_2:
    start: [1.0, 1.34]
    goal: [18.5, 6.74, 19.5, 8.24]
    radius: 0.3
obstacles:
  obstacle_1:
  - [13.653, 3.213]
  - [13.005, 1.547]
  - [14.772, 1.819]
  obstacle_2:
  - [7.705, 1.141]
  - [7.053, 2.179]
  - [6.611, 1.902]
  - [7.262, 0.863]
  obstacle_3:
  - [11.115, 1.866]
  - [10.178, 2.003]
  - [9.759, 1.154]
  - [10.437, 0.494]
  - [11.274, 0.934]
  obstacle_4:
  - [10.411, 5.354]
  - [11.619, 6.539]
  - [10.972, 7.199]
  - [9.765, 6.013]
  obstacle_5:
  - [12.092, 9.508]
  - [11.384, 9.617]
  - [11.061, 8.976]
  - [11.571, 8.472]
  - [12.208, 8.801]
clearance: 0.0
separation: 0.6
