task: path_drones
id: t2_19
tier: 2
seed: 5400020
reference: {answer: "{\n  \"drone_1\": [[2.07, 3.68, 0], [6.58, 2.11, 2.3878]],\n  \"drone_2\": [[2.27,\
    \ 0.88, 0], [2.27, 0.88, 0.95], [4.7593, 2.4505, 2.4217], [7.7, 4.12, 4.1125]],\n  \"drone_3\": [[0.66,\
    \ 4.7, 0], [4.8031, 2.9261, 2.2535], [4.8506, 2.9116, 2.2784], [4.9, 2.9068, 2.3033], [5.1, 2.9068,\
    \ 2.4033], [5.1494, 2.9116, 2.4282], [5.1969, 2.9261, 2.4531], [5.2407, 2.9495, 2.478], [8.37, 5,\
    \ 4.3487]]\n}", cost: 4.3487, lower_bound: 4.019568, bound_method: max over robots of the shortest
    path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false,
  solver: visibility, seconds: 0.163}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.07, 3.68]
    goal: [6.58, 1.51, 7.18, 2.11]
    radius: 0.15
  drone_2:
    start: [2.27, 0.88]
    goal: [7.7, 4.12, 8.3, 4.72]
    radius: 0.15
  drone_3:
    start: [0.66, 4.7]
    goal: [8.37, 5.0, 8.97, 5.6]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.24]
  - [4.9, 2.24]
  wall_upper:
  - [4.9, 3.16]
  - [5.1, 3.16]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
