task: path_drones
id: t1_07
tier: 1
seed: 5300008
reference: {answer: "{\n  \"drone_1\": [[2.17, 2.44, 0], [5.1494, 2.8166, 1.5016], [5.1969, 2.8311, 1.5265],\
    \ [5.2407, 2.8545, 1.5514], [8.22, 4.6, 3.2779]],\n  \"drone_2\": [[0.78, 0.42, 0], [4.8031, 2.3689,\
    \ 2.2352], [4.8506, 2.3834, 2.2601], [4.9, 2.3882, 2.285], [6.73, 2.3882, 3.2]]\n}", cost: 3.2779,
  lower_bound: 3.276376, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.042}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.17, 2.44]
    goal: [8.22, 4.6, 8.82, 5.2]
    radius: 0.15
  drone_2:
    start: [0.78, 0.42]
    goal: [6.73, 2.29, 7.33, 2.89]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.135]
  - [4.9, 2.135]
  wall_upper:
  - [4.9, 3.065]
  - [5.1, 3.065]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
