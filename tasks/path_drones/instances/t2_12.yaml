task: path_drones
id: t2_12
tier: 2
seed: 5400013
reference: {answer: "{\n  \"drone_1\": [[2.41, 5.47, 0], [4.6895, 2.5243, 1.8624], [4.7209, 2.4859, 1.8873],\
    \ [4.7593, 2.4545, 1.9122], [6.77, 0.85, 3.1985]],\n  \"drone_2\": [[1.02, 4.46, 0], [1.02, 4.46,\
    \ 0.35], [4.7593, 2.4545, 2.4716], [4.8031, 2.4311, 2.4965], [4.8506, 2.4166, 2.5214], [8.36, 1.36,\
    \ 4.354]],\n  \"drone_3\": [[1.86, 4.12, 0], [1.86, 4.12, 0.5], [4.7593, 2.4545, 2.1719], [4.8031,\
    \ 2.4311, 2.1968], [4.8506, 2.4166, 2.2217], [4.9, 2.4118, 2.2466], [7.05, 2.36, 3.322]]\n}", cost: 4.354,
  lower_bound: 4.002959, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.039}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.41, 5.47]
    goal: [6.77, 0.25, 7.37, 0.85]
    radius: 0.15
  drone_2:
    start: [1.02, 4.46]
    goal: [8.36, 0.76, 8.96, 1.36]
    radius: 0.15
  drone_3:
    start: [1.86, 4.12]
    goal: [7.05, 1.76, 7.65, 2.36]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.715]
  - [4.9, 1.715]
  wall_upper:
  - [4.9, 2.665]
  - [5.1, 2.665]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
