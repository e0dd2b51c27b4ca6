task: path_drones
id: t2_03
tier: 2
seed: 5400004
reference: {answer: "{\n  \"drone_1\": [[1.66, 4.45, 0], [4.7593, 2.0295, 1.9663], [4.8031, 2.0061, 1.9912],\
    \ [7.99, 0.97, 3.6668]],\n  \"drone_2\": [[0.47, 2.29, 0], [0.47, 2.29, 0.1], [4.9, 1.9868, 2.3202],\
    \ [5.1, 1.9868, 2.4202], [5.1494, 1.9916, 2.4451], [5.1969, 2.0061, 2.47], [5.2407, 2.0295, 2.4949],\
    \ [5.2791, 2.0609, 2.5198], [6.6, 3.31, 3.4288]],\n  \"drone_3\": [[2.31, 0.74, 0], [4.8031, 1.5739,\
    \ 1.3145], [4.8506, 1.5884, 1.3394], [6.81, 1.98, 2.3385]]\n}", cost: 3.6668, lower_bound: 3.665697,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.037}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.66, 4.45]
    goal: [7.99, 0.37, 8.59, 0.97]
    radius: 0.15
  drone_2:
    start: [0.47, 2.29]
    goal: [6.6, 3.31, 7.2, 3.91]
    radius: 0.15
  drone_3:
    start: [2.31, 0.74]
    goal: [6.81, 1.98, 7.41, 2.58]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.34]
  - [4.9, 1.34]
  wall_upper:
  - [4.9, 2.24]
  - [5.1, 2.24]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
