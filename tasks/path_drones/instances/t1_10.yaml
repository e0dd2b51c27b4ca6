task: path_drones
id: t1_10
tier: 1
seed: 5300011
reference: {answer: "{\n  \"drone_1\": [[2.55, 2.07, 0], [4.9, 2.0368, 1.1752], [5.1, 2.0368, 1.2752],\
    \ [5.1494, 2.0416, 1.3001], [5.1969, 2.0561, 1.325], [5.2407, 2.0795, 1.3499], [5.2791, 2.1109, 1.3748],\
    \ [7.56, 3.99, 2.8525]],\n  \"drone_2\": [[1.7, 4.95, 0], [4.7209, 2.1109, 2.0729], [4.7593, 2.0795,\
    \ 2.0978], [4.8031, 2.0561, 2.1227], [4.8506, 2.0416, 2.1476], [4.9, 2.0368, 2.1725], [5.1, 2.0368,\
    \ 2.2725], [5.1494, 2.0416, 2.2974], [5.1969, 2.0561, 2.3223], [5.2407, 2.0795, 2.3472], [5.2791,\
    \ 2.1109, 2.3721], [6.42, 3.15, 3.1437]]\n}", cost: 3.1437, lower_bound: 3.067099, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.034}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.55, 2.07]
    goal: [7.56, 3.99, 8.16, 4.59]
    radius: 0.15
  drone_2:
    start: [1.7, 4.95]
    goal: [6.42, 3.15, 7.02, 3.75]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.41]
  - [4.9, 1.41]
  wall_upper:
  - [4.9, 2.29]
  - [5.1, 2.29]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
