task: path_racecars
id: t1_18
tier: 1
seed: 5200031
reference: {answer: "{\n  \"car_1\": [[1, 4.25, 0], [10.1729982, 4.0970417, 4.5871367], [10.1754989, 4.097,\
    \ 4.5883872], [10.178, 4.097, 4.5896378], [10.1818987, 4.097, 4.5915871], [10.1896935, 4.0972026,\
    \ 4.5954858], [10.1935869, 4.0974052, 4.5974352], [12.3884131, 4.2115948, 5.6963325], [12.3923065,\
    \ 4.2117974, 5.6982818], [12.4001013, 4.212, 5.7021805], [12.404, 4.212, 5.7041299], [18.5, 4.212,\
    \ 8.7521299]]\n}", cost: 8.752129924068182, lower_bound: 8.752128395, bound_method: 'max over robots
    of the exact shortest path of the disk among the obstacles (tangent graph with circular arcs, margin
    and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true, solver: exact, seconds: 0.047}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 10.94
robots:
  car_1:
    start: [1.0, 4.25]
    goal: [18.5, 3.26, 19.5, 4.76]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.025, 5.29]
  - [10.178, 4.397]
  - [10.374, 5.842]
  obstacle_2:
  - [13.35, 3.524]
  - [12.404, 3.912]
  - [11.742, 3.132]
  - [12.279, 2.262]
  - [13.273, 2.504]
  obstacle_3:
  - [6.228, 7.813]
  - [7.131, 9.03]
  - [6.673, 9.37]
  - [5.77, 8.153]
clearance: 0.0
separation: 0.6
