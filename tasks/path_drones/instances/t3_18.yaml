task: path_drones
id: t3_18
tier: 3
seed: 5500019
reference: {answer: "{\n  \"drone_1\": [[1.39, 0.44, 0], [4.8031, 2.1739, 1.9142], [8.62, 4.06, 4.043]],\n\
    \  \"drone_2\": [[1.93, 2.98, 0], [1.93, 2.98, 0.05], [4.8506, 2.3916, 1.5397], [8.12, 1.89, 3.1936]],\n\
    \  \"drone_3\": [[2.06, 4.67, 0], [2.06, 4.67, 0.45], [4.7209, 2.4609, 2.1793], [4.7593, 2.4295, 2.2042],\
    \ [4.8031, 2.4061, 2.2291], [4.8506, 2.3916, 2.254], [4.9, 2.3868, 2.2789], [6.36, 2.3868, 3.0089]],\n\
    \  \"drone_4\": [[2.56, 0.99, 0], [4.8031, 2.1739, 1.2682], [4.8506, 2.1884, 1.2931], [4.9, 2.1932,\
    \ 1.318], [5.1, 2.1932, 1.418], [5.1494, 2.1884, 1.4429], [9, 1.1, 3.4437]]\n}", cost: 4.043, lower_bound: 4.042857,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.109}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 7.5
robots:
  drone_1:
    start: [1.39, 0.44]
    goal: [8.62, 4.06, 9.22, 4.66]
    radius: 0.15
  drone_2:
    start: [1.93, 2.98]
    goal: [8.12, 1.29, 8.72, 1.89]
    radius: 0.15
  drone_3:
    start: [2.06, 4.67]
    goal: [6.36, 2.14, 6.96, 2.74]
    radius: 0.15
  drone_4:
    start: [2.56, 0.99]
    goal: [9.0, 0.5, 9.6, 1.1]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.94]
  - [4.9, 1.94]
  wall_upper:
  - [4.9, 2.64]
  - [5.1, 2.64]
  - [5.1, 6.0]
  - [4.9, 6.0]
  obstacle_1:
  - [3.504, 4.182]
  - [4.307, 4.315]
  - [4.205, 4.924]
  - [3.403, 4.79]
clearance: 0.1
separation: 0.5
