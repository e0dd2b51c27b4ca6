task: path_drones
id: t2_17
tier: 2
seed: 5400018
reference: {answer: "{\n  \"drone_1\": [[2.32, 1.21, 0], [4.8031, 2.0389, 1.309], [4.8506, 2.0534, 1.3339],\
    \ [4.9, 2.0582, 1.3588], [8.71, 2.0582, 3.2638]],\n  \"drone_2\": [[1.8, 2.91, 0], [4.8506, 2.5066,\
    \ 1.5386], [4.9, 2.5018, 1.5635], [5.1, 2.5018, 1.6635], [5.1494, 2.5066, 1.6884], [5.1969, 2.5211,\
    \ 1.7133], [8.96, 3.72, 3.6881]],\n  \"drone_3\": [[1.34, 1.87, 0], [4.9, 2.0582, 1.7825], [5.1, 2.0582,\
    \ 1.8825], [5.1494, 2.0534, 1.9074], [5.1969, 2.0389, 1.9323], [7.36, 1.2, 3.0924]]\n}", cost: 3.6881,
  lower_bound: 3.680326, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.048}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.32, 1.21]
    goal: [8.71, 1.86, 9.31, 2.46]
    radius: 0.15
  drone_2:
    start: [1.8, 2.91]
    goal: [8.96, 3.72, 9.56, 4.32]
    radius: 0.15
  drone_3:
    start: [1.34, 1.87]
    goal: [7.36, 0.6, 7.96, 1.2]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.805]
  - [4.9, 1.805]
  wall_upper:
  - [4.9, 2.755]
  - [5.1, 2.755]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
