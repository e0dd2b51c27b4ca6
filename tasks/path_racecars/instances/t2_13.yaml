task: path_racecars
id: t2_13
tier: 2
seed: 5300018
reference: {answer: "{\n  \"car_1\": [[1, 4.92, 0], [6.8051128, 5.0339422, 2.9031154], [6.8080561, 5.034,\
    \ 2.9045874], [6.811, 5.034, 2.9060593], [18.5, 5.034, 8.7505593]]\n}", cost: 8.75055935, lower_bound: 8.750558737,
  bound_method: 'max over robots of the exact shortest path of the disk among the obstacles (tangent graph
    with circular arcs, margin and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true,
  solver: exact, seconds: 0.048}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 10.93
robots:
  car_1:
    start: [1.0, 4.92]
    goal: [18.5, 4.5, 19.5, 6.0]
    radius: 0.3
obstacles:
  obstacle_1:
  - [13.235, 7.372]
  - [14.101, 6.428]
  - [14.486, 7.649]
  obstacle_2:
  - [12.75, 1.463]
  - [14.743, 1.495]
  - [14.729, 2.37]
  - [12.736, 2.338]
  obstacle_3:
  - [7.325, 7.095]
  - [7.881, 8.325]
  - [7.323, 8.577]
  - [6.767, 7.347]
  obstacle_4:
  - [9.947, 4.36]
  - [9.093, 2.382]
  - [11.233, 2.631]
  obstacle_5:
  - [6.911, 2.921]
  - [6.811, 4.734]
  - [5.562, 4.665]
  - [5.663, 2.852]
clearance: 0.0
separation: 0.6
