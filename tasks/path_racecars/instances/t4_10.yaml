task: path_racecars
id: t4_10
tier: 4
seed: 5500011
reference: {answer: "{\n  \"car_1\": [[1, 3.23, 0], [1, 3.23, 0.23], [8.6669651, 5.0707107, 4.1724158],\
    \ [8.6714694, 5.0717921, 4.174732], [8.6805404, 5.0736757, 4.1793642], [8.6896653, 5.0752784, 4.1839965],\
    \ [8.6988352, 5.0765986, 4.1886287], [8.7034384, 5.0771168, 4.1909449], [18.5, 6.18, 9.1201682]],\n\
    \  \"car_2\": [[1, 7.18, 0], [18.5, 4.94, 8.8213888]]\n}", cost: 9.120168232565355, lower_bound: 8.890166103,
  bound_method: 'max over robots of the exact shortest path of the disk among the obstacles (tangent graph
    with circular arcs, margin and goal widened by the validator''s 1e-6 m slack) over v_max', proven: false,
  solver: exact, seconds: 0.408}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.11
robots:
  car_1:
    start: [1.0, 3.23]
    goal: [18.5, 6.18, 19.5, 7.68]
    radius: 0.3
  car_2:
    start: [1.0, 7.18]
    goal: [18.5, 3.44, 19.5, 4.94]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.526, 3.996]
  - [8.737, 4.779]
  - [7.749, 4.271]
  - [7.927, 3.173]
  - [9.025, 3.004]
  obstacle_2:
  - [12.409, 4.851]
  - [12.149, 2.559]
  - [14.264, 3.48]
  obstacle_3:
  - [11.34, 8.281]
  - [9.148, 9.302]
  - [9.36, 6.893]
  obstacle_4:
  - [6.642, 0.389]
  - [7.504, 1.846]
  - [6.564, 2.402]
  - [5.702, 0.945]
  obstacle_5:
  - [12.62, 8.637]
  - [12.964, 7.491]
  - [14.16, 7.464]
  - [14.555, 8.593]
  - [13.603, 9.318]
  obstacle_6:
  - [7.285, 7.093]
  - [7.046, 8.822]
  - [5.835, 8.654]
  - [6.073, 6.926]
clearance: 0.0
separation: 0.6
