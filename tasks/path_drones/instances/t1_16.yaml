task: path_drones
id: t1_16
tier: 1
seed: 5300017
reference: {answer: "{\n  \"drone_1\": [[2, 2.24, 0], [4.8506, 2.7784, 1.4505], [4.9, 2.7832, 1.4754],\
    \ [5.1, 2.7832, 1.5754], [5.1494, 2.7784, 1.6003], [5.1969, 2.7639, 1.6252], [5.2407, 2.7405, 1.6501],\
    \ [8.01, 1.23, 3.2274]],\n  \"drone_2\": [[0.81, 3.05, 0], [5.1, 2.7832, 2.1492], [7.86, 2.54, 3.5346]]\n\
    }", cost: 3.5346, lower_bound: 3.534452, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.024}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.0, 2.24]
    goal: [8.01, 0.63, 8.61, 1.23]
    radius: 0.15
  drone_2:
    start: [0.81, 3.05]
    goal: [7.86, 1.94, 8.46, 2.54]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.53]
  - [4.9, 2.53]
  wall_upper:
  - [4.9, 3.35]
  - [5.1, 3.35]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
