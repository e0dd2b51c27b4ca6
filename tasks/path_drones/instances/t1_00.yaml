task: path_drones
id: t1_00
tier: 1
seed: 5300001
reference: {answer: "{\n  \"drone_1\": [[2.69, 3.39, 0], [8.1, 1.09, 2.9393069]],\n  \"drone_2\": [[1.72,\
    \ 2.64, 0], [4.8937065, 2.5600792, 1.5873563], [4.8968527, 2.56, 1.5889299], [4.9, 2.56, 1.5905036],\
    \ [5.1, 2.56, 1.6905036], [5.1021358, 2.56, 1.6915715], [5.1064069, 2.560073, 1.6937073], [5.1106761,\
    \ 2.5602189, 1.6958432], [5.1128091, 2.5603284, 1.6969111], [5.1142247, 2.560401, 1.6976198], [5.1156394,\
    \ 2.5604897, 1.6983285], [7.82, 2.73, 3.0531625]]\n}", cost: 3.0531625195311576, lower_bound: 3.053161571,
  bound_method: 'max over robots of the exact shortest path of the disk among the obstacles (tangent graph
    with circular arcs, margin and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true,
  solver: exact, seconds: 0.049}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 3.81
robots:
  drone_1:
    start: [2.69, 3.39]
    goal: [8.1, 0.49, 8.7, 1.09]
    radius: 0.15
  drone_2:
    start: [1.72, 2.64]
    goal: [7.82, 2.73, 8.42, 3.33]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.95]
  - [4.9, 1.95]
  wall_upper:
  - [4.9, 2.81]
  - [5.1, 2.81]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
