task: path_drones
id: t2_13
tier: 2
seed: 5400014
reference: {answer: "{\n  \"drone_1\": [[1.3, 4.11, 0], [1.6726, 4.4826, 0.2635], [4.8031, 3.0511, 1.9847],\
    \ [4.8506, 3.0366, 2.0096], [8.78, 2.3, 4.0086]],\n  \"drone_2\": [[2.28, 3.55, 0], [2.28, 3.55, 0.95],\
    \ [7.54, 2.15, 3.6716]],\n  \"drone_3\": [[1.64, 2.86, 0], [5.1, 3.0318, 1.7322], [5.1494, 3.0366,\
    \ 1.7571], [5.1969, 3.0511, 1.782], [5.2407, 3.0745, 1.8069], [5.2791, 3.1059, 1.8318], [7.06, 5.16,\
    \ 3.1912]]\n}", cost: 4.0086, lower_bound: 3.8534, bound_method: max over robots of the shortest path
    among inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false,
  solver: visibility, seconds: 0.051}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.3, 4.11]
    goal: [8.78, 1.7, 9.38, 2.3]
    radius: 0.15
  drone_2:
    start: [2.28, 3.55]
    goal: [7.54, 1.55, 8.14, 2.15]
    radius: 0.15
  drone_3:
    start: [1.64, 2.86]
    goal: [7.06, 5.16, 7.66, 5.76]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.455]
  - [4.9, 2.455]
  wall_upper:
  - [4.9, 3.285]
  - [5.1, 3.285]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
