task: path_drones
id: t2_07
tier: 2
seed: 5400008
reference: {answer: "{\n  \"drone_1\": [[2.82, 2.59, 0], [5.1, 2.6218, 1.1402], [5.1494, 2.6266, 1.1651],\
    \ [5.1969, 2.6411, 1.19], [5.2407, 2.6645, 1.2149], [8.08, 4.51, 2.9081]],\n  \"drone_2\": [[0.88,\
    \ 5.25, 0], [4.7593, 2.6645, 2.331], [4.8031, 2.6411, 2.3559], [4.8506, 2.6266, 2.3808], [4.9, 2.6218,\
    \ 2.4057], [5.1, 2.6218, 2.5057], [5.1494, 2.6266, 2.5306], [7.66, 2.92, 3.7945]],\n  \"drone_3\"\
    : [[1.13, 2.75, 0], [8.7, 1.79, 3.8154]]\n}", cost: 3.8154, lower_bound: 3.815315, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.04}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.82, 2.59]
    goal: [8.08, 4.51, 8.68, 5.11]
    radius: 0.15
  drone_2:
    start: [0.88, 5.25]
    goal: [7.66, 2.92, 8.26, 3.52]
    radius: 0.15
  drone_3:
    start: [1.13, 2.75]
    goal: [8.7, 1.19, 9.3, 1.79]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.965]
  - [4.9, 1.965]
  wall_upper:
  - [4.9, 2.875]
  - [5.1, 2.875]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
