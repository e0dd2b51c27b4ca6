task: path_drones
id: t1_19
tier: 1
seed: 5300020
reference: {answer: "{\n  \"drone_1\": [[2.68, 3.2, 0], [6.35, 3.03, 1.8369676]],\n  \"drone_2\": [[1.36,\
    \ 1.26, 0], [7.41, 4.31, 3.3876614]]\n}", cost: 3.387661435267698, lower_bound: 3.387660763, bound_method: 'max
    over robots of the exact shortest path of the disk among the obstacles (tangent graph with circular
    arcs, margin and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true, solver: exact,
  seconds: 0.032}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 4.23
robots:
  drone_1:
    start: [2.68, 3.2]
    goal: [6.35, 2.43, 6.95, 3.03]
    radius: 0.15
  drone_2:
    start: [1.36, 1.26]
    goal: [7.41, 4.31, 8.01, 4.91]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.72]
  - [4.9, 2.72]
  wall_upper:
  - [4.9, 3.6]
  - [5.1, 3.6]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
