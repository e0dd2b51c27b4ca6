task: path_drones
id: t1_00
tier: 1
seed: 5300001
reference: {answer: "{\n  \"drone_1\": [[2.69, 3.39, 0], [8.1, 1.09, 2.9394]],\n  \"drone_2\": [[1.72,\
    \ 2.64, 0], [4.9, 2.5568, 1.5906], [5.1, 2.5568, 1.6906], [7.82, 2.73, 3.0534]]\n}", cost: 3.0534,
  lower_bound: 3.052975, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.052}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.69, 3.39]
    goal: [8.1, 0.49, 8.7, 1.09]
    radius: 0.15
  drone_2:
    start: [1.72, 2.64]
    goal: [7.82, 2.73, 8.42, 3.33]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.95]
  - [4.9, 1.95]
  wall_upper:
  - [4.9, 2.81]
  - [5.1, 2.81]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
