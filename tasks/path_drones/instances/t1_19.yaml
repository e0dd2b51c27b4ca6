task: path_drones
id: t1_19
tier: 1
seed: 5300020
reference: {answer: "{\n  \"drone_1\": [[2.68, 3.2, 0], [6.35, 3.03, 1.837]],\n  \"drone_2\": [[1.36,\
    \ 1.26, 0], [7.41, 4.31, 3.3877]]\n}", cost: 3.3877, lower_bound: 3.387661, bound_method: max over
    robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided
    by v_max, proven: false, solver: visibility, seconds: 0.025}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.68, 3.2]
    goal: [6.35, 2.43, 6.95, 3.03]
    radius: 0.15
  drone_2:
    start: [1.36, 1.26]
    goal: [7.41, 4.31, 8.01, 4.91]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.72]
  - [4.9, 2.72]
  wall_upper:
  - [4.9, 3.6]
  - [5.1, 3.6]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
