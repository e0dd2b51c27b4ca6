task: path_drones
id: t1_01
tier: 1
seed: 5300002
reference: {answer: "{\n  \"drone_1\": [[1.25, 2.39, 0], [4.8506, 2.8934, 1.8179], [4.9, 2.8982, 1.8428],\
    \ [5.1, 2.8982, 1.9428], [5.1494, 2.8934, 1.9677], [8.81, 2.14, 3.8364]],\n  \"drone_2\": [[1.31,\
    \ 5.26, 0], [4.7593, 3.3645, 1.968], [4.8031, 3.3411, 1.9929], [4.8506, 3.3266, 2.0178], [4.9, 3.3218,\
    \ 2.0427], [5.1, 3.3218, 2.1427], [5.1494, 3.3266, 2.1676], [5.1969, 3.3411, 2.1925], [8.18, 4.71,\
    \ 3.8336]]\n}", cost: 3.8364, lower_bound: 3.832513, bound_method: max over robots of the shortest
    path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false,
  solver: visibility, seconds: 0.028}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.25, 2.39]
    goal: [8.81, 1.54, 9.41, 2.14]
    radius: 0.15
  drone_2:
    start: [1.31, 5.26]
    goal: [8.18, 4.71, 8.78, 5.31]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.645]
  - [4.9, 2.645]
  wall_upper:
  - [4.9, 3.575]
  - [5.1, 3.575]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
