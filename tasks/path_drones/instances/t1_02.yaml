task: path_drones
id: t1_02
tier: 1
seed: 5300003
reference: {answer: "{\n  \"drone_1\": [[2, 3.54, 0], [4.7593, 1.7695, 1.6393], [4.8031, 1.7461, 1.6642],\
    \ [4.8506, 1.7316, 1.6891], [8.05, 1.41, 3.2969]],\n  \"drone_2\": [[2.42, 1.42, 0], [5.1494, 1.7316,\
    \ 1.3736], [5.1969, 1.7461, 1.3985], [5.2407, 1.7695, 1.4234], [5.2791, 1.8009, 1.4483], [5.3105,\
    \ 1.8393, 1.4732], [7.01, 4.05, 2.8675]]\n}", cost: 3.2969, lower_bound: 3.293673, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.04}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.0, 3.54]
    goal: [8.05, 0.81, 8.65, 1.41]
    radius: 0.15
  drone_2:
    start: [2.42, 1.42]
    goal: [7.01, 4.05, 7.61, 4.65]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 1.1]
  - [4.9, 1.1]
  wall_upper:
  - [4.9, 1.98]
  - [5.1, 1.98]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
