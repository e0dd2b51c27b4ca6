task: path_racecars
id: t2_14
tier: 2
seed: 5300020
reference: {answer: "{\n  \"car_1\": [[1, 5.19, 0], [13.5737272, 5.4949118, 6.2887118], [13.577363, 5.495,\
    \ 6.2905303], [13.581, 5.495, 6.2923488], [18.5, 5.495, 8.7518488]]\n}", cost: 8.751848800000001,
  lower_bound: 8.751848094, bound_method: 'max over robots of the exact shortest path of the disk among
    the obstacles (tangent graph with circular arcs, margin and goal widened by the validator''s 1e-6
    m slack) over v_max', proven: true, solver: exact, seconds: 0.07}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 10.93
robots:
  car_1:
    start: [1.0, 5.19]
    goal: [18.5, 4.66, 19.5, 6.16]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.003, 2.535]
  - [8.357, 3.357]
  - [8.468, 1.522]
  obstacle_2:
  - [6.728, 7.348]
  - [5.544, 6.8]
  - [6.61, 6.049]
  obstacle_3:
  - [8.417, 8.676]
  - [8.545, 7.839]
  - [9.381, 7.702]
  - [9.77, 8.454]
  - [9.174, 9.057]
  obstacle_4:
  - [11.69, 5.904]
  - [12.891, 7.567]
  - [12.122, 8.122]
  - [10.921, 6.459]
  obstacle_5:
  - [14.604, 5.033]
  - [13.581, 5.195]
  - [13.111, 4.272]
  - [13.843, 3.54]
  - [14.766, 4.01]
clearance: 0.0
separation: 0.6
