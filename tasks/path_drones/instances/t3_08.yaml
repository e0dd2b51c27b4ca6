task: path_drones
id: t3_08
tier: 3
seed: 5500009
reference: {answer: "{\n  \"drone_1\": [[1.93, 0.85, 0], [4.7593, 2.6905, 1.6877], [4.8031, 2.7139, 1.7126],\
    \ [7.47, 3.97, 3.1866]],\n  \"drone_2\": [[0.64, 1.78, 0], [0.64, 1.78, 0.3], [5.1494, 2.9716, 2.6321],\
    \ [5.1969, 2.9861, 2.657], [6.36, 3.59, 3.3123]],\n  \"drone_3\": [[0.67, 4.02, 0], [5.1494, 2.7284,\
    \ 2.331], [5.1969, 2.7139, 2.3559], [5.2407, 2.6905, 2.3808], [6.9, 1.6, 3.3736]],\n  \"drone_4\"\
    : [[2.86, 3.64, 0], [4.8031, 2.9861, 1.0251], [4.8506, 2.9716, 1.05], [4.9, 2.9668, 1.0749], [5.1,\
    \ 2.9668, 1.1749], [5.1494, 2.9716, 1.1998], [8.78, 4.03, 3.0907]]\n}", cost: 3.3736, lower_bound: 3.371867,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.213}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 7.5
robots:
  drone_1:
    start: [1.93, 0.85]
    goal: [7.47, 3.97, 8.07, 4.57]
    radius: 0.15
  drone_2:
    start: [0.64, 1.78]
    goal: [6.36, 3.59, 6.96, 4.19]
    radius: 0.15
  drone_3:
    start: [0.67, 4.02]
    goal: [6.9, 1.0, 7.5, 1.6]
    radius: 0.15
  drone_4:
    start: [2.86, 3.64]
    goal: [8.78, 4.03, 9.38, 4.63]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.48]
  - [4.9, 2.48]
  wall_upper:
  - [4.9, 3.22]
  - [5.1, 3.22]
  - [5.1, 6.0]
  - [4.9, 6.0]
  obstacle_1:
  - [2.142, 4.773]
  - [2.109, 5.364]
  - [1.731, 5.343]
  - [1.764, 4.752]
clearance: 0.1
separation: 0.5
