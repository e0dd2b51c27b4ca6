task: path_drones
id: t1_11
tier: 1
seed: 5300012
reference: {answer: "{\n  \"drone_1\": [[2.19, 0.56, 0], [4.7209, 2.9591, 1.7437], [4.7593, 2.9905, 1.7686],\
    \ [4.8031, 3.0139, 1.7935], [4.8506, 3.0284, 1.8184], [4.9, 3.0332, 1.8433], [8.4, 3.0332, 3.5933]],\n\
    \  \"drone_2\": [[1.01, 1.88, 0], [1.01, 1.88, 0.1], [4.8506, 3.0284, 2.1044], [7.51, 3.64, 3.4689]]\n\
    }", cost: 3.5933, lower_bound: 3.582074, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.034}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.19, 0.56]
    goal: [8.4, 2.83, 9.0, 3.43]
    radius: 0.15
  drone_2:
    start: [1.01, 1.88]
    goal: [7.51, 3.64, 8.11, 4.24]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.78]
  - [4.9, 2.78]
  wall_upper:
  - [4.9, 3.68]
  - [5.1, 3.68]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
