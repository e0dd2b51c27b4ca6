task: path_drones
id: t2_04
tier: 2
seed: 5400005
reference: {answer: "{\n  \"drone_1\": [[2.81, 4.05, 0], [4.9, 3.8618, 1.0493], [5.1, 3.8618, 1.1493],\
    \ [5.1494, 3.8666, 1.1742], [8.11, 4.75, 2.719]],\n  \"drone_2\": [[2.54, 5.58, 0], [4.7593, 3.9045,\
    \ 1.3904], [8.61, 1.67, 3.6165]],\n  \"drone_3\": [[0.66, 2.91, 0], [4.8506, 3.4334, 2.1116], [4.9,\
    \ 3.4382, 2.1365], [5.1, 3.4382, 2.2365], [5.1494, 3.4334, 2.2614], [5.1969, 3.4189, 2.2863], [5.2407,\
    \ 3.3955, 2.3112], [7.77, 1.34, 3.9409]]\n}", cost: 3.9409, lower_bound: 3.906697, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.049}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [2.81, 4.05]
    goal: [8.11, 4.75, 8.71, 5.35]
    radius: 0.15
  drone_2:
    start: [2.54, 5.58]
    goal: [8.61, 1.07, 9.21, 1.67]
    radius: 0.15
  drone_3:
    start: [0.66, 2.91]
    goal: [7.77, 0.74, 8.37, 1.34]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 3.185]
  - [4.9, 3.185]
  wall_upper:
  - [4.9, 4.115]
  - [5.1, 4.115]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
