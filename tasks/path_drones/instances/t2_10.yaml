task: path_drones
id: t2_10
tier: 2
seed: 5400011
reference: {answer: "{\n  \"drone_1\": [[2.16, 4.72, 0], [2.16, 4.72, 0.4], [4.7209, 2.2859, 2.1666],\
    \ [4.7593, 2.2545, 2.1915], [4.8031, 2.2311, 2.2164], [4.8506, 2.2166, 2.2413], [4.9, 2.2118, 2.2662],\
    \ [5.1, 2.2118, 2.3662], [5.1494, 2.2166, 2.3911], [6.34, 2.57, 3.0121]],\n  \"drone_2\": [[1.2, 3.69,\
    \ 0], [4.8031, 2.2311, 1.9437], [4.8506, 2.2166, 1.9686], [7.75, 1.34, 3.4832]],\n  \"drone_3\": [[2.45,\
    \ 3.4, 0], [4.8031, 2.2311, 1.3138], [4.8506, 2.2166, 1.3387], [4.9, 2.2118, 1.3636], [5.1, 2.2118,\
    \ 1.4636], [5.1494, 2.2166, 1.4885], [8.54, 2.85, 3.2132]]\n}", cost: 3.4832, lower_bound: 3.482823,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.054}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.16, 4.72]
    goal: [6.34, 2.57, 6.94, 3.17]
    radius: 0.15
  drone_2:
    start: [1.2, 3.69]
    goal: [7.75, 0.74, 8.35, 1.34]
    radius: 0.15
  drone_3:
    start: [2.45, 3.4]
    goal: [8.54, 2.85, 9.14, 3.45]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.675]
  - [4.9, 1.675]
  wall_upper:
  - [4.9, 2.465]
  - [5.1, 2.465]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
