task: path_racecars
id: t4_06
tier: 4
seed: 5500007
reference: {answer: "{\n  \"car_1\": [[1, 1.17, 0], [5.7183, 4.0297, 2.7587], [5.7779, 4.0515, 2.7905],\
    \ [14.0622, 6.3135, 7.0843], [14.1198, 6.3281, 7.1141], [18.5, 6.79, 9.3164]],\n  \"car_2\": [[1,\
    \ 7.08, 0], [1, 7.08, 0.6], [5.9959, 5.2882, 3.2538], [12.0889, 3.7455, 6.3965], [12.1478, 3.7369,\
    \ 6.4263], [18.5, 3.7369, 9.6024]]\n}", cost: 9.6024, lower_bound: 9.251367, bound_method: max over
    robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided
    by v_max, proven: false, solver: visibility, seconds: 0.283}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 1.17]
    goal: [18.5, 6.79, 19.5, 8.29]
    radius: 0.3
  car_2:
    start: [1.0, 7.08]
    goal: [18.5, 3.5, 19.5, 5.0]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.165, 2.648]
  - [8.061, 3.172]
  - [8.659, 1.088]
  obstacle_2:
  - [12.162, 4.04]
  - [14.569, 4.907]
  - [14.165, 6.028]
  - [11.758, 5.161]
  obstacle_3:
  - [10.42, 6.73]
  - [9.124, 8.554]
  - [8.387, 8.031]
  - [9.682, 6.206]
  obstacle_4:
  - [7.544, 6.99]
  - [6.436, 7.581]
  - [5.53, 6.71]
  - [6.08, 5.58]
  - [7.324, 5.753]
  obstacle_5:
  - [5.044, 3.123]
  - [5.397, 2.159]
  - [6.423, 2.197]
  - [6.704, 3.185]
  - [5.852, 3.757]
  obstacle_6:
  - [13.139, 1.772]
  - [11.642, 1.828]
  - [12.342, 0.504]
clearance: 0.0
separation: 0.6
