task: path_drones
id: t3_03
tier: 3
seed: 5500004
reference: {answer: "{\n  \"drone_1\": [[1.38, 1.01, 0], [1.38, 1.01, 0.45], [4.8031, 2.8239, 2.3871],\
    \ [8.59, 4.7, 4.5002]],\n  \"drone_2\": [[0.56, 2.64, 0], [4.9, 2.8432, 2.1724], [8.54, 2.8432, 3.9924]],\n\
    \  \"drone_3\": [[1.67, 5.26, 0], [4.7593, 3.2195, 1.8512], [4.8031, 3.1961, 1.8761], [4.8506, 3.1816,\
    \ 1.901], [4.9, 3.1768, 1.9259], [5.1, 3.1768, 2.0259], [5.1494, 3.1816, 2.0508], [8.28, 3.71, 3.6383]],\n\
    \  \"drone_4\": [[2.49, 1.86, 0], [5.1969, 3.1961, 1.5094], [5.2407, 3.2195, 1.5343], [5.2791, 3.2509,\
    \ 1.5592], [6.61, 4.51, 2.4753]]\n}", cost: 4.5002, lower_bound: 4.050032, bound_method: max over
    robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided
    by v_max, proven: false, solver: visibility, seconds: 0.089}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 7.5
robots:
  drone_1:
    start: [1.38, 1.01]
    goal: [8.59, 4.7, 9.19, 5.3]
    radius: 0.15
  drone_2:
    start: [0.56, 2.64]
    goal: [8.54, 2.44, 9.14, 3.04]
    radius: 0.15
  drone_3:
    start: [1.67, 5.26]
    goal: [8.28, 3.71, 8.88, 4.31]
    radius: 0.15
  drone_4:
    start: [2.49, 1.86]
    goal: [6.61, 4.51, 7.21, 5.11]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.59]
  - [4.9, 2.59]
  wall_upper:
  - [4.9, 3.43]
  - [5.1, 3.43]
  - [5.1, 6.0]
  - [4.9, 6.0]
  obstacle_1:
  - [3.457, 5.439]
  - [3.414, 5.005]
  - [3.813, 4.829]
  - [4.104, 5.155]
  - [3.884, 5.532]
clearance: 0.1
separation: 0.5
