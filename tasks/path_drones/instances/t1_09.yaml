task: path_drones
id: t1_09
tier: 1
seed: 5300010
reference: {answer: "{\n  \"drone_1\": [[2.64, 5.28, 0], [4.6895, 2.3943, 1.7698], [4.7209, 2.3559, 1.7947],\
    \ [4.7593, 2.3245, 1.8196], [4.8031, 2.3011, 1.8445], [4.8506, 2.2866, 1.8694], [4.9, 2.2818, 1.8943],\
    \ [5.1, 2.2818, 1.9943], [5.1494, 2.2866, 2.0192], [5.1969, 2.3011, 2.0441], [6.91, 3.2, 3.0115]],\n\
    \  \"drone_2\": [[1.86, 2.49, 0], [4.9, 2.2818, 1.5236], [8.58, 2.2818, 3.3636]]\n}", cost: 3.3636,
  lower_bound: 3.363452, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.038}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.64, 5.28]
    goal: [6.91, 3.2, 7.51, 3.8]
    radius: 0.15
  drone_2:
    start: [1.86, 2.49]
    goal: [8.58, 1.74, 9.18, 2.34]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.685]
  - [4.9, 1.685]
  wall_upper:
  - [4.9, 2.535]
  - [5.1, 2.535]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
