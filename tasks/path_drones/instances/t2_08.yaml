task: path_drones
id: t2_08
tier: 2
seed: 5400009
reference: {answer: "{\n  \"drone_1\": [[1.79, 4.29, 0], [1.79, 4.29, 1.15], [4.8506, 3.7766, 2.7017],\
    \ [4.9, 3.7718, 2.7266], [6.66, 3.7718, 3.6066]],\n  \"drone_2\": [[0.83, 1.02, 0], [5.2407, 3.8145,\
    \ 2.6108], [5.2791, 3.8459, 2.6357], [6.57, 4.96, 3.4883]],\n  \"drone_3\": [[0.85, 3.59, 0], [8.67,\
    \ 3.59, 3.91]]\n}", cost: 3.91, lower_bound: 3.91, bound_method: max over robots of the shortest path
    among inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: true,
  solver: visibility, seconds: 0.052}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.79, 4.29]
    goal: [6.66, 3.25, 7.26, 3.85]
    radius: 0.15
  drone_2:
    start: [0.83, 1.02]
    goal: [6.57, 4.96, 7.17, 5.56]
    radius: 0.15
  drone_3:
    start: [0.85, 3.59]
    goal: [8.67, 3.49, 9.27, 4.09]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 3.135]
  - [4.9, 3.135]
  wall_upper:
  - [4.9, 4.025]
  - [5.1, 4.025]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
