task: path_drones
id: t1_08
tier: 1
seed: 5300009
reference: {answer: "{\n  \"drone_1\": [[0.67, 1.61, 0], [6.96, 4.6, 3.4823]],\n  \"drone_2\": [[2.28,\
    \ 1.53, 0], [4.7593, 3.4905, 1.5805], [4.8031, 3.5139, 1.6054], [4.8506, 3.5284, 1.6303], [4.9, 3.5332,\
    \ 1.6552], [5.1, 3.5332, 1.7552], [5.1494, 3.5284, 1.7801], [5.1969, 3.5139, 1.805], [5.2407, 3.4905,\
    \ 1.8299], [8.8, 1.57, 3.8521]]\n}", cost: 3.8521, lower_bound: 3.618172, bound_method: max over robots
    of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by
    v_max, proven: false, solver: visibility, seconds: 0.03}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [0.67, 1.61]
    goal: [6.96, 4.6, 7.56, 5.2]
    radius: 0.15
  drone_2:
    start: [2.28, 1.53]
    goal: [8.8, 0.97, 9.4, 1.57]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 3.28]
  - [4.9, 3.28]
  wall_upper:
  - [4.9, 4.2]
  - [5.1, 4.2]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
