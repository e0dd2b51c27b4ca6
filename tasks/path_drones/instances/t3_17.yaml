task: path_drones
id: t3_17
tier: 3
seed: 5500018
reference: {answer: "{\n  \"drone_1\": [[0.49, 4.6, 0], [5.1494, 4.1134, 2.3424], [5.1969, 4.0989, 2.3673],\
    \ [6.8, 3.33, 3.2563]],\n  \"drone_2\": [[1.82, 4.56, 0], [5.1494, 4.1134, 1.6797], [5.1969, 4.0989,\
    \ 1.7046], [5.2407, 4.0755, 1.7295], [9, 1.56, 3.9912]],\n  \"drone_3\": [[1.9, 3.09, 0], [1.9, 3.09,\
    \ 0.25], [6.65, 4.8, 2.7743]],\n  \"drone_4\": [[2.52, 5.1, 0], [4.8031, 4.3811, 1.1969], [4.8506,\
    \ 4.3666, 1.2218], [8.06, 3.75, 2.8559]]\n}", cost: 3.9912, lower_bound: 3.989028, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.113}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 7.5
robots:
  drone_1:
    start: [0.49, 4.6]
    goal: [6.8, 2.73, 7.4, 3.33]
    radius: 0.15
  drone_2:
    start: [1.82, 4.56]
    goal: [9.0, 0.96, 9.6, 1.56]
    radius: 0.15
  drone_3:
    start: [1.9, 3.09]
    goal: [6.65, 4.8, 7.25, 5.4]
    radius: 0.15
  drone_4:
    start: [2.52, 5.1]
    goal: [8.06, 3.15, 8.66, 3.75]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 3.865]
  - [4.9, 3.865]
  wall_upper:
  - [4.9, 4.615]
  - [5.1, 4.615]
  - [5.1, 6.0]
  - [4.9, 6.0]
  obstacle_1:
  - [3.741, 2.552]
  - [3.09, 2.177]
  - [3.74, 1.801]
clearance: 0.1
separation: 0.5
