task: path_drones
id: t1_17
tier: 1
seed: 5300018
reference: {answer: "{\n  \"drone_1\": [[1.1, 3.57, 0], [5.1494, 2.9134, 2.0512], [5.1969, 2.8989, 2.0761],\
    \ [5.2407, 2.8755, 2.101], [5.2791, 2.8441, 2.1259], [6.31, 1.79, 2.8632]],\n  \"drone_2\": [[2.91,\
    \ 0.84, 0], [4.7209, 2.8441, 1.3506], [4.7593, 2.8755, 1.3755], [4.8031, 2.8989, 1.4004], [4.8506,\
    \ 2.9134, 1.4253], [4.9, 2.9182, 1.4502], [5.1, 2.9182, 1.5502], [5.1494, 2.9134, 1.5751], [5.1969,\
    \ 2.8989, 1.6], [8.42, 1.82, 3.2995]]\n}", cost: 3.2995, lower_bound: 3.027375, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.031}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.1, 3.57]
    goal: [6.31, 1.19, 6.91, 1.79]
    radius: 0.15
  drone_2:
    start: [2.91, 0.84]
    goal: [8.42, 1.22, 9.02, 1.82]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.665]
  - [4.9, 2.665]
  wall_upper:
  - [4.9, 3.535]
  - [5.1, 3.535]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
