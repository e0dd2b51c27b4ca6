task: path_drones
id: t2_14
tier: 2
seed: 5400015
reference: {answer: "{\n  \"drone_1\": [[2.49, 0.95, 0], [4.7209, 3.2891, 1.6162], [4.7593, 3.3205, 1.6411],\
    \ [4.8031, 3.3439, 1.666], [4.8506, 3.3584, 1.6909], [4.9, 3.3632, 1.7158], [5.1, 3.3632, 1.8158],\
    \ [5.1494, 3.3584, 1.8407], [8.88, 2.8, 3.7268]],\n  \"drone_2\": [[0.53, 2.09, 0], [4.8506, 3.3584,\
    \ 2.2515], [4.9, 3.3632, 2.2764], [5.1, 3.3632, 2.3764], [5.1494, 3.3584, 2.4013], [5.1969, 3.3439,\
    \ 2.4262], [5.2407, 3.3205, 2.4511], [8.6, 0.93, 4.5127]],\n  \"drone_3\": [[0.97, 4.88, 0], [0.97,\
    \ 4.88, 0.45], [5.1969, 3.3439, 2.6987], [5.2407, 3.3205, 2.7236], [7.58, 1.87, 4.0999]]\n}", cost: 4.5127,
  lower_bound: 4.345603, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.066}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.49, 0.95]
    goal: [8.88, 2.2, 9.48, 2.8]
    radius: 0.15
  drone_2:
    start: [0.53, 2.09]
    goal: [8.6, 0.33, 9.2, 0.93]
    radius: 0.15
  drone_3:
    start: [0.97, 4.88]
    goal: [7.58, 1.27, 8.18, 1.87]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 3.11]
  - [4.9, 3.11]
  wall_upper:
  - [4.9, 4.03]
  - [5.1, 4.03]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
