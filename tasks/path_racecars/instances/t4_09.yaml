task: path_racecars
id: t4_09
tier: 4
seed: 5500010
reference: {answer: "{\n  \"car_1\": [[1, 8.52, 0], [5.2019853, 7.0508109, 2.2257132], [5.2021631, 7.0507487,\
    \ 2.2258074], [5.2023409, 7.0506868, 2.2259015], [18.5, 2.42, 9.2663383]],\n  \"car_2\": [[1, 2.26,\
    \ 0], [8.6543513, 2.4536918, 3.8284008], [8.713701, 2.457636, 3.8581411], [13.1825391, 2.8550369,\
    \ 6.1013777], [18.5531085, 3.2631085, 8.7944028]]\n}", cost: 9.2663383, lower_bound: 9.26633762, bound_method: 'max
    over robots of the exact shortest path of the disk among the obstacles (tangent graph with circular
    arcs, margin and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true, solver: exact,
  seconds: 0.417}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.58
robots:
  car_1:
    start: [1.0, 8.52]
    goal: [18.5, 0.92, 19.5, 2.42]
    radius: 0.3
  car_2:
    start: [1.0, 2.26]
    goal: [18.5, 2.96, 19.5, 4.46]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.093, 4.603]
  - [6.612, 5.179]
  - [6.183, 3.333]
  - [8.664, 2.757]
  obstacle_2:
  - [12.501, 7.805]
  - [13.529, 6.766]
  - [13.914, 8.176]
  obstacle_3:
  - [13.482, 0.561]
  - [13.932, 2.381]
  - [13.228, 2.555]
  - [12.778, 0.735]
  obstacle_4:
  - [5.301, 7.334]
  - [7.284, 7.741]
  - [7.11, 8.587]
  - [5.127, 8.18]
  obstacle_5:
  - [10.536, 6.412]
  - [10.699, 7.913]
  - [9.579, 8.034]
  - [9.416, 6.534]
  obstacle_6:
  - [5.48, 1.528]
  - [6.316, 0.33]
  - [6.936, 1.653]
clearance: 0.0
separation: 0.6
