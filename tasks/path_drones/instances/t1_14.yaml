task: path_drones
id: t1_14
tier: 1
seed: 5300015
reference: {answer: "{\n  \"drone_1\": [[0.83, 5.47, 0], [4.7593, 3.3395, 2.2349], [4.8031, 3.3161, 2.2598],\
    \ [4.8506, 3.3016, 2.2847], [4.9, 3.2968, 2.3096], [5.1, 3.2968, 2.4096], [5.1494, 3.3016, 2.4345],\
    \ [5.1969, 3.3161, 2.4594], [5.2407, 3.3395, 2.4843], [5.2791, 3.3709, 2.5092], [6.76, 4.78, 3.5313]],\n\
    \  \"drone_2\": [[2.61, 1.14, 0], [4.7593, 2.8405, 1.3704], [4.8031, 2.8639, 1.3953], [4.8506, 2.8784,\
    \ 1.4202], [4.9, 2.8832, 1.4451], [5.1, 2.8832, 1.5451], [5.1494, 2.8784, 1.57], [6.95, 2.62, 2.4796]]\n\
    }", cost: 3.5313, lower_bound: 3.095485, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.025}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [0.83, 5.47]
    goal: [6.76, 4.78, 7.36, 5.38]
    radius: 0.15
  drone_2:
    start: [2.61, 1.14]
    goal: [6.95, 2.02, 7.55, 2.62]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.63]
  - [4.9, 2.63]
  wall_upper:
  - [4.9, 3.55]
  - [5.1, 3.55]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
