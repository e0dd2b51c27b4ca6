task: path_racecars
id: t1_03
tier: 1
seed: 5200007
reference: {answer: "{\n  \"car_1\": [[1, 1.53, 0], [12.4524358, 3.0094724, 5.7738013], [12.4536271, 3.0096263,\
    \ 5.7744019], [12.4548171, 3.0097897, 5.7750025], [18.5, 3.84, 8.8259648]]\n}", cost: 8.825964866069045,
  lower_bound: 8.825964243, bound_method: 'max over robots of the exact shortest path of the disk among
    the obstacles (tangent graph with circular arcs, margin and goal widened by the validator''s 1e-6
    m slack) over v_max', proven: true, solver: exact, seconds: 0.025}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.03
robots:
  car_1:
    start: [1.0, 1.53]
    goal: [18.5, 3.84, 19.5, 5.34]
    radius: 0.3
obstacles:
  obstacle_1:
  - [6.972, 6.128]
  - [5.592, 6.863]
  - [5.646, 5.301]
  obstacle_2:
  - [10.656, 4.414]
  - [11.133, 3.222]
  - [12.414, 3.307]
  - [12.729, 4.552]
  - [11.642, 5.236]
  obstacle_3:
  - [7.602, 8.729]
  - [8.937, 7.071]
  - [9.706, 9.056]
clearance: 0.0
separation: 0.6
