task: path_drones
id: t1_03
tier: 1
seed: 5300004
reference: {answer: "{\n  \"drone_1\": [[1.05, 5.36, 0], [5.1494, 4.1834, 2.1325], [5.1969, 4.1689, 2.1574],\
    \ [7.79, 2.87, 3.6076]],\n  \"drone_2\": [[2.55, 4.04, 0], [4.9, 4.1882, 1.1774], [5.1, 4.1882, 1.2774],\
    \ [5.1494, 4.1834, 1.3023], [5.1969, 4.1689, 1.3272], [5.2407, 4.1455, 1.3521], [8.2, 1.73, 3.2621]]\n\
    }", cost: 3.6076, lower_bound: 3.606766, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.026}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.05, 5.36]
    goal: [7.79, 2.27, 8.39, 2.87]
    radius: 0.15
  drone_2:
    start: [2.55, 4.04]
    goal: [8.2, 1.13, 8.8, 1.73]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 3.935]
  - [4.9, 3.935]
  wall_upper:
  - [4.9, 4.745]
  - [5.1, 4.745]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
