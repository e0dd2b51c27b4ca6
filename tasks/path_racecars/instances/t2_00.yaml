task: path_racecars
id: t2_00
tier: 2
seed: 5300001
reference: {answer: "{\n  \"car_1\": [[1, 4.01, 0], [5.257, 3.2818, 2.1595], [6.67, 3.1508, 2.8691], [18.5,\
    \ 3.1508, 8.7841]]\n}", cost: 8.7841, lower_bound: 8.780622, bound_method: max over robots of the
    shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max,
  proven: false, solver: visibility, seconds: 0.108}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 4.01]
    goal: [18.5, 2.6, 19.5, 4.1]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.663, 5.335]
  - [9.139, 4.355]
  - [9.909, 3.554]
  - [10.909, 4.039]
  - [10.757, 5.14]
  obstacle_2:
  - [8.222, 8.128]
  - [6.627, 8.559]
  - [7.051, 6.963]
  obstacle_3:
  - [12.257, 8.935]
  - [12.278, 7.307]
  - [13.677, 8.14]
  obstacle_4:
  - [13.736, 1.779]
  - [13.185, 2.391]
  - [12.432, 2.056]
  - [12.519, 1.237]
  - [13.324, 1.066]
  obstacle_5:
  - [6.698, 3.453]
  - [6.865, 5.258]
  - [5.453, 5.389]
  - [5.285, 3.584]
clearance: 0.0
separation: 0.6
