task: path_racecars
id: t2_18
tier: 2
seed: 5300024
reference: {answer: "{\n  \"car_1\": [[1, 6.64, 0], [18.5, 7.44, 8.7591381]]\n}", cost: 8.7591381, lower_bound: 8.759137563,
  bound_method: 'max over robots of the exact shortest path of the disk among the obstacles (tangent graph
    with circular arcs, margin and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true,
  solver: exact, seconds: 0.06}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 10.94
robots:
  car_1:
    start: [1.0, 6.64]
    goal: [18.5, 7.44, 19.5, 8.94]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.709, 8.639]
  - [7.174, 8.148]
  - [7.475, 7.486]
  - [8.197, 7.569]
  - [8.342, 8.281]
  obstacle_2:
  - [11.418, 5.995]
  - [11.117, 5.271]
  - [11.713, 4.761]
  - [12.382, 5.17]
  - [12.2, 5.933]
  obstacle_3:
  - [7.902, 2.76]
  - [6.373, 2.793]
  - [6.35, 1.736]
  - [7.879, 1.703]
  obstacle_4:
  - [11.397, 1.132]
  - [10.153, 1.965]
  - [9.85, 1.513]
  - [11.093, 0.679]
  obstacle_5:
  - [10.887, 9.253]
  - [10.413, 8.209]
  - [11.259, 7.435]
  - [12.257, 8.001]
  - [12.027, 9.125]
clearance: 0.0
separation: 0.6
