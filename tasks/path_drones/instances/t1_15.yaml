task: path_drones
id: t1_15
tier: 1
seed: 5300016
reference: {answer: "{\n  \"drone_1\": [[1.04, 1.36, 0], [4.8506, 1.7384, 1.9147], [4.9, 1.7432, 1.9396],\
    \ [5.1, 1.7432, 2.0396], [5.1494, 1.7384, 2.0645], [5.1969, 1.7239, 2.0894], [7.17, 0.83, 3.1725]],\n\
    \  \"drone_2\": [[0.97, 4.14, 0], [4.8031, 2.1761, 2.1535], [4.8506, 2.1616, 2.1784], [4.9, 2.1568,\
    \ 2.2033], [5.1, 2.1568, 2.3033], [5.1494, 2.1616, 2.3282], [5.1969, 2.1761, 2.3531], [5.2407, 2.1995,\
    \ 2.378], [8.7, 4.13, 4.3588]]\n}", cost: 4.3588, lower_bound: 4.262707, bound_method: max over robots
    of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by
    v_max, proven: false, solver: visibility, seconds: 0.142}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.04, 1.36]
    goal: [7.17, 0.23, 7.77, 0.83]
    radius: 0.15
  drone_2:
    start: [0.97, 4.14]
    goal: [8.7, 4.13, 9.3, 4.73]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.49]
  - [4.9, 1.49]
  wall_upper:
  - [4.9, 2.41]
  - [5.1, 2.41]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
