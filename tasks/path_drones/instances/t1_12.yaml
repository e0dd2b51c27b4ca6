task: path_drones
id: t1_12
tier: 1
seed: 5300013
reference: {answer: "{\n  \"drone_1\": [[1.6, 2.2, 0], [4.8031, 3.4839, 1.7255], [4.8506, 3.4984, 1.7504],\
    \ [4.9, 3.5032, 1.7753], [5.1, 3.5032, 1.8753], [5.1494, 3.4984, 1.9002], [5.1969, 3.4839, 1.9251],\
    \ [5.2407, 3.4605, 1.95], [5.2791, 3.4291, 1.9749], [5.3105, 3.3907, 1.9998], [5.3339, 3.3469, 2.0247],\
    \ [6.36, 1.07, 3.2735]],\n  \"drone_2\": [[0.7, 2.01, 0], [4.8031, 3.4839, 2.18], [4.8506, 3.4984,\
    \ 2.2049], [4.9, 3.5032, 2.2298], [5.1, 3.5032, 2.3298], [5.1494, 3.4984, 2.3547], [8.08, 3.13, 3.8316]]\n\
    }", cost: 3.8316, lower_bound: 3.827191, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.033}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.6, 2.2]
    goal: [6.36, 0.47, 6.96, 1.07]
    radius: 0.15
  drone_2:
    start: [0.7, 2.01]
    goal: [8.08, 2.53, 8.68, 3.13]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 3.25]
  - [4.9, 3.25]
  wall_upper:
  - [4.9, 4.15]
  - [5.1, 4.15]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
