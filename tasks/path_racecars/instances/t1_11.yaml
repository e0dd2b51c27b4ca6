task: path_racecars
id: t1_11
tier: 1
seed: 5200016
reference: {answer: "{\n  \"car_1\": [[1, 6.45, 0], [13.7097154, 4.727717, 6.4129386], [13.7137197, 4.7271744,\
    \ 6.414959], [13.7217547, 4.7263053, 6.4189999], [13.7298101, 4.7256529, 6.4230408], [13.7378802,\
    \ 4.7252177, 6.4270818], [13.7459591, 4.725, 6.4311227], [13.75, 4.725, 6.4331431], [18.5, 4.725,\
    \ 8.8081431]]\n}", cost: 8.80814316631007, lower_bound: 8.808141326, bound_method: 'max over robots
    of the exact shortest path of the disk among the obstacles (tangent graph with circular arcs, margin
    and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true, solver: exact, seconds: 0.027}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.01
robots:
  car_1:
    start: [1.0, 6.45]
    goal: [18.5, 3.81, 19.5, 5.31]
    radius: 0.3
obstacles:
  obstacle_1:
  - [14.449, 5.466]
  - [13.475, 7.012]
  - [12.776, 6.571]
  - [13.75, 5.025]
  obstacle_2:
  - [12.436, 2.771]
  - [12.276, 1.707]
  - [13.238, 1.226]
  - [13.993, 1.992]
  - [13.497, 2.947]
  obstacle_3:
  - [10.018, 2.689]
  - [8.752, 2.717]
  - [8.334, 1.522]
  - [9.342, 0.756]
  - [10.382, 1.477]
clearance: 0.0
separation: 0.6
