task: path_drones
id: t1_06
tier: 1
seed: 5300007
reference: {answer: "{\n  \"drone_1\": [[1.56, 5.58, 0], [4.7209, 2.4009, 2.2416], [4.7593, 2.3695, 2.2665],\
    \ [4.8031, 2.3461, 2.2914], [4.8506, 2.3316, 2.3163], [4.9, 2.3268, 2.3412], [5.1, 2.3268, 2.4412],\
    \ [5.1494, 2.3316, 2.4661], [5.1969, 2.3461, 2.491], [5.2407, 2.3695, 2.5159], [5.2791, 2.4009, 2.5408],\
    \ [7.96, 5.04, 4.4218]],\n  \"drone_2\": [[0.85, 2.15, 0], [5.1, 2.0332, 2.1259], [5.1494, 2.0284,\
    \ 2.1508], [7.93, 1.32, 3.5856]]\n}", cost: 4.4218, lower_bound: 3.584699, bound_method: max over
    robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided
    by v_max, proven: false, solver: visibility, seconds: 0.033}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.56, 5.58]
    goal: [7.96, 5.04, 8.56, 5.64]
    radius: 0.15
  drone_2:
    start: [0.85, 2.15]
    goal: [7.93, 0.72, 8.53, 1.32]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.78]
  - [4.9, 1.78]
  wall_upper:
  - [4.9, 2.58]
  - [5.1, 2.58]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
