task: path_drones
id: t2_01
tier: 2
seed: 5400002
reference: {answer: "{\n  \"drone_1\": [[0.51, 2.11, 0], [5.1, 2.1568, 2.2952], [8.81, 2.44, 4.1556]],\n\
    \  \"drone_2\": [[2.1, 1.62, 0], [4.9, 1.7432, 1.4014], [5.1, 1.7432, 1.5014], [5.1494, 1.7384, 1.5263],\
    \ [7.83, 0.96, 2.922]],\n  \"drone_3\": [[2.37, 4.01, 0], [2.37, 4.01, 0.9], [4.7593, 2.1995, 2.399],\
    \ [4.8031, 2.1761, 2.4239], [4.8506, 2.1616, 2.4488], [4.9, 2.1568, 2.4737], [7.02, 2.1568, 3.5337]]\n\
    }", cost: 4.1556, lower_bound: 4.155412, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.038}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [0.51, 2.11]
    goal: [8.81, 2.44, 9.41, 3.04]
    radius: 0.15
  drone_2:
    start: [2.1, 1.62]
    goal: [7.83, 0.36, 8.43, 0.96]
    radius: 0.15
  drone_3:
    start: [2.37, 4.01]
    goal: [7.02, 2.01, 7.62, 2.61]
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
