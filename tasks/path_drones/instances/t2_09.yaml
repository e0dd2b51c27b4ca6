task: path_drones
id: t2_09
tier: 2
seed: 5400010
reference: {answer: "{\n  \"drone_1\": [[2.99, 2.47, 0], [4.8031, 3.0339, 0.9494], [4.8506, 3.0484, 0.9743],\
    \ [4.9, 3.0532, 0.9992], [9.06, 3.07, 3.0793]],\n  \"drone_2\": [[1.33, 2.88, 0], [5.1494, 3.3916,\
    \ 1.9268], [5.1969, 3.4061, 1.9517], [8.58, 4.46, 3.7235]],\n  \"drone_3\": [[2.76, 1.19, 0], [4.7209,\
    \ 2.9791, 1.3273], [4.7593, 3.0105, 1.3522], [4.8031, 3.0339, 1.3771], [4.8506, 3.0484, 1.402], [4.9,\
    \ 3.0532, 1.4269], [5.1, 3.0532, 1.5269], [5.1494, 3.0484, 1.5518], [5.1969, 3.0339, 1.5767], [5.2407,\
    \ 3.0105, 1.6016], [5.2791, 2.9791, 1.6265], [7.08, 1.05, 2.9461]]\n}", cost: 3.7235, lower_bound: 3.723041,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.042}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.99, 2.47]
    goal: [9.06, 3.07, 9.66, 3.67]
    radius: 0.15
  drone_2:
    start: [1.33, 2.88]
    goal: [8.58, 4.46, 9.18, 5.06]
    radius: 0.15
  drone_3:
    start: [2.76, 1.19]
    goal: [7.08, 0.45, 7.68, 1.05]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.8]
  - [4.9, 2.8]
  wall_upper:
  - [4.9, 3.64]
  - [5.1, 3.64]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
