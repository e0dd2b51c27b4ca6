task: path_drones
id: t2_18
tier: 2
seed: 5400019
reference: {answer: "{\n  \"drone_1\": [[1.37, 2.43, 0], [5.1969, 3.8461, 2.0403], [7.28, 4.63, 3.1532]],\n\
    \  \"drone_2\": [[1.58, 1.42, 0], [1.58, 1.42, 0.15], [5.2407, 3.8695, 2.3524], [5.2791, 3.9009, 2.3773],\
    \ [6.31, 4.76, 3.0483]],\n  \"drone_3\": [[2.43, 2.04, 0], [4.7593, 3.4505, 1.3616], [4.8031, 3.4739,\
    \ 1.3865], [4.8506, 3.4884, 1.4114], [4.9, 3.4932, 1.4363], [5.1, 3.4932, 1.5363], [5.1494, 3.4884,\
    \ 1.5612], [8.88, 3.06, 3.4388]]\n}", cost: 3.4388, lower_bound: 3.430188, bound_method: max over
    robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided
    by v_max, proven: false, solver: visibility, seconds: 0.06}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.37, 2.43]
    goal: [7.28, 4.63, 7.88, 5.23]
    radius: 0.15
  drone_2:
    start: [1.58, 1.42]
    goal: [6.31, 4.76, 6.91, 5.36]
    radius: 0.15
  drone_3:
    start: [2.43, 2.04]
    goal: [8.88, 2.46, 9.48, 3.06]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 3.24]
  - [4.9, 3.24]
  wall_upper:
  - [4.9, 4.08]
  - [5.1, 4.08]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
