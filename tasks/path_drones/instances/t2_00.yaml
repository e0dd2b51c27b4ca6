task: path_drones
id: t2_00
tier: 2
seed: 5400001
reference: {answer: "{\n  \"drone_1\": [[1.51, 4.11, 0], [5.1969, 2.9089, 1.9389], [8.14, 1.52, 3.5661]],\n\
    \  \"drone_2\": [[1.91, 0.43, 0], [1.91, 0.43, 0.45], [4.7209, 2.8541, 2.3059], [4.7593, 2.8855, 2.3308],\
    \ [4.8031, 2.9089, 2.3557], [4.8506, 2.9234, 2.3806], [6.64, 3.45, 3.3133]],\n  \"drone_3\": [[0.66,\
    \ 4.2, 0], [4.8506, 3.1766, 2.1569], [4.9, 3.1718, 2.1818], [5.1, 3.1718, 2.2818], [5.1494, 3.1766,\
    \ 2.3067], [5.1969, 3.1911, 2.3316], [5.2407, 3.2145, 2.3565], [7.59, 4.66, 3.7357]]\n}", cost: 3.7357,
  lower_bound: 3.71339, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.053}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.51, 4.11]
    goal: [8.14, 0.92, 8.74, 1.52]
    radius: 0.15
  drone_2:
    start: [1.91, 0.43]
    goal: [6.64, 3.45, 7.24, 4.05]
    radius: 0.15
  drone_3:
    start: [0.66, 4.2]
    goal: [7.59, 4.66, 8.19, 5.26]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.675]
  - [4.9, 2.675]
  wall_upper:
  - [4.9, 3.425]
  - [5.1, 3.425]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
