task: path_drones
id: t1_18
tier: 1
seed: 5300019
reference: {answer: "{\n  \"drone_1\": [[2.76, 5.14, 0], [4.7209, 3.5259, 1.2699], [4.7593, 3.4945, 1.2948],\
    \ [4.8031, 3.4711, 1.3197], [4.8506, 3.4566, 1.3446], [4.9, 3.4518, 1.3695], [8.41, 3.4518, 3.1245]],\n\
    \  \"drone_2\": [[2.09, 0.98, 0], [7.15, 4.87, 3.1913]]\n}", cost: 3.1913, lower_bound: 3.191226,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.022}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.76, 5.14]
    goal: [8.41, 3.19, 9.01, 3.79]
    radius: 0.15
  drone_2:
    start: [2.09, 0.98]
    goal: [7.15, 4.87, 7.75, 5.47]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.795]
  - [4.9, 2.795]
  wall_upper:
  - [4.9, 3.705]
  - [5.1, 3.705]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
