task: path_drones
id: t1_04
tier: 1
seed: 5300005
reference: {answer: "{\n  \"drone_1\": [[1.33, 1.41, 0], [9.05, 4.96, 4.2486]],\n  \"drone_2\": [[0.98,\
    \ 3.78, 0], [0.98, 3.78, 0.3], [4.8506, 3.1866, 2.258], [4.9, 3.1818, 2.2829], [7.31, 3.1818, 3.4879]]\n\
    }", cost: 4.2486, lower_bound: 4.248556, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.051}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [1.33, 1.41]
    goal: [9.05, 4.96, 9.65, 5.56]
    radius: 0.15
  drone_2:
    start: [0.98, 3.78]
    goal: [7.31, 3.1, 7.91, 3.7]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 2.605]
  - [4.9, 2.605]
  wall_upper:
  - [4.9, 3.435]
  - [5.1, 3.435]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
