task: path_drones
id: t1_13
tier: 1
seed: 5300014
reference: {answer: "{\n  \"drone_1\": [[0.5, 0.48, 0], [4.8506, 1.7734, 2.2694], [4.9, 1.7782, 2.2943],\
    \ [5.1, 1.7782, 2.3943], [8.69, 1.63, 4.1909]],\n  \"drone_2\": [[2.6, 3.34, 0], [4.7593, 2.1245,\
    \ 1.239], [4.8031, 2.1011, 1.2639], [4.8506, 2.0866, 1.2888], [4.9, 2.0818, 1.3137], [5.1, 2.0818,\
    \ 1.4137], [5.1494, 2.0866, 1.4386], [5.1969, 2.1011, 1.4635], [5.2407, 2.1245, 1.4884], [8.47, 4.72,\
    \ 3.56]]\n}", cost: 4.1909, lower_bound: 4.189905, bound_method: max over robots of the shortest path
    among inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false,
  solver: visibility, seconds: 0.029}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [0.5, 0.48]
    goal: [8.69, 1.03, 9.29, 1.63]
    radius: 0.15
  drone_2:
    start: [2.6, 3.34]
    goal: [8.47, 4.72, 9.07, 5.32]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.525]
  - [4.9, 1.525]
  wall_upper:
  - [4.9, 2.335]
  - [5.1, 2.335]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
