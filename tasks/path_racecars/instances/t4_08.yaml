task: path_racecars
id: t4_08
tier: 4
seed: 5500009
reference: {answer: "{\n  \"car_1\": [[1, 5.41, 0], [11.1731, 6.2081, 5.1022], [12.6381, 6.4331, 5.8433],\
    \ [18.5, 7.34, 8.8092]],\n  \"car_2\": [[1, 2.24, 0], [5.3026, 2.7542, 2.1667], [18.5, 4.1, 8.7997]]\n\
    }", cost: 8.8092, lower_bound: 8.808959, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.512}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 5.41]
    goal: [18.5, 7.34, 19.5, 8.84]
    radius: 0.3
  car_2:
    start: [1.0, 2.24]
    goal: [18.5, 4.1, 19.5, 5.6]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.334, 2.612]
  - [8.47, 2.136]
  - [8.656, 1.168]
  - [9.634, 1.045]
  - [10.053, 1.937]
  obstacle_2:
  - [7.437, 8.376]
  - [7.775, 7.152]
  - [9.043, 7.095]
  - [9.49, 8.283]
  - [8.497, 9.075]
  obstacle_3:
  - [12.592, 6.733]
  - [12.261, 8.894]
  - [10.795, 8.669]
  - [11.127, 6.508]
  obstacle_4:
  - [11.673, 1.728]
  - [13.707, 2.299]
  - [13.466, 3.159]
  - [11.431, 2.588]
  obstacle_5:
  - [7.249, 2.166]
  - [5.316, 2.451]
  - [6.036, 0.635]
  obstacle_6:
  - [8.822, 5.434]
  - [9.288, 4.103]
  - [10.207, 5.173]
clearance: 0.0
separation: 0.6
