task: path_drones
id: t1_05
tier: 1
seed: 5300006
reference: {answer: "{\n  \"drone_1\": [[2.13, 4.52, 0], [4.7593, 2.9745, 1.525], [4.8031, 2.9511, 1.5499],\
    \ [4.8506, 2.9366, 1.5748], [4.9, 2.9318, 1.5997], [5.1, 2.9318, 1.6997], [5.1494, 2.9366, 1.7246],\
    \ [5.1969, 2.9511, 1.7495], [5.2407, 2.9745, 1.7744], [5.2791, 3.0059, 1.7993], [7.4, 5.08, 3.2826]],\n\
    \  \"drone_2\": [[0.59, 5.03, 0], [6.58, 2.03, 3.3497]]\n}", cost: 3.3497, lower_bound: 3.349631,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.049}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.13, 4.52]
    goal: [7.4, 5.08, 8.0, 5.68]
    radius: 0.15
  drone_2:
    start: [0.59, 5.03]
    goal: [6.58, 1.43, 7.18, 2.03]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.255]
  - [4.9, 2.255]
  wall_upper:
  - [4.9, 3.185]
  - [5.1, 3.185]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
