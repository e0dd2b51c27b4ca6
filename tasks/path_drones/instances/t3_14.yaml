task: path_drones
id: t3_14
tier: 3
seed: 5500015
reference: {answer: "{\n  \"drone_1\": [[1.88, 2.98, 0], [9.03, 4.64, 3.6701]],\n  \"drone_2\": [[1.32,\
    \ 3.8, 0], [1.32, 3.8, 0.05], [4.9, 3.7768, 1.8401], [5.1, 3.7768, 1.9401], [5.1494, 3.7816, 1.965],\
    \ [5.1969, 3.7961, 1.9899], [7.28, 4.78, 3.1418]],\n  \"drone_3\": [[0.55, 4.88, 0], [4.8506, 3.7816,\
    \ 2.2194], [4.9, 3.7768, 2.2443], [8.44, 3.7768, 4.0143]],\n  \"drone_4\": [[2.97, 4.09, 0], [5.1494,\
    \ 3.4984, 1.1292], [5.1969, 3.4839, 1.1541], [5.2407, 3.4605, 1.179], [8.85, 1.25, 3.2953]]\n}", cost: 4.0143,
  lower_bound: 4.013621, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.217}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 7.5
robots:
  drone_1:
    start: [1.88, 2.98]
    goal: [9.03, 4.64, 9.63, 5.24]
    radius: 0.15
  drone_2:
    start: [1.32, 3.8]
    goal: [7.28, 4.78, 7.88, 5.38]
    radius: 0.15
  drone_3:
    start: [0.55, 4.88]
    goal: [8.44, 3.62, 9.04, 4.22]
    radius: 0.15
  drone_4:
    start: [2.97, 4.09]
    goal: [8.85, 0.65, 9.45, 1.25]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 3.25]
  - [4.9, 3.25]
  wall_upper:
  - [4.9, 4.03]
  - [5.1, 4.03]
  - [5.1, 6.0]
  - [4.9, 6.0]
  obstacle_1:
  - [3.574, 1.102]
  - [3.221, 1.154]
  - [3.062, 0.835]
  - [3.317, 0.585]
  - [3.633, 0.75]
clearance: 0.1
separation: 0.5
